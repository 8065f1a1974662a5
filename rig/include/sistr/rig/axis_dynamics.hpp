#pragma once
// One gantry axis as the recording format's nominal model describes it (section 5): it follows
// its setpoint with no lag beyond one rig sample while the motion stays inside the axis's
// limits, a commanded speed below the seed paper's Table 1 minimum does not move it (stiction),
// and faster or harder motion is limited to the maximum speed and acceleration. Units are those
// of the axis: m, m/s, m/s^2 or rad, rad/s, rad/s^2; dt in seconds.
//
// Per step of dt towards setpoint s_k (previous setpoint s_{k-1}, position p, velocity v):
//   v_c = (s_k - s_{k-1}) / dt                         commanded speed
//   0 < |v_c| < v_min          -> v = 0, p unchanged   (stiction)
//   r   = s_{k-1} - p                                   lag behind the previous setpoint
//   v*  = v_c + sign(r) min(|r| / dt, b(|r|))
//   v   = clamp(v*, v - a_max dt, v + a_max dt), then clamp to +-v_max;  p += v dt
// With r = 0 this is v* = (s_k - p)/dt: no lag. b(e) is the discrete braking curve, the fastest
// speed from which stepping down by a_max dt per sample covers exactly e, so a residual error
// closes (also while the setpoint stands still) without overshoot.
#include "sistr/rig/rig_limits.hpp"

namespace sistr::rig {

class AxisDynamics {
  public:
    // Starts at rest at `position`, with that as its previous setpoint. `setpoint_quantum` is
    // one count of the setpoint register (RegisterLayout::position_unit), m or rad.
    AxisDynamics(const AxisLimits& limits, double position, double setpoint_quantum = 1e-6);

    // Moves towards `setpoint` for dt > 0 (dt <= 0 does nothing). The position stays inside
    // [min_position, max_position]; a setpoint outside it is followed up to the limit.
    void Track(double setpoint, double dt);
    // Controlled stop: decelerates at max_acceleration to zero speed, then holds.
    void ControlledStop(double dt);
    // Emergency stop: zero speed now.
    void Halt() { velocity_ = 0.0; }
    // Makes `setpoint` the previous setpoint, so the next Track sees no commanded jump from it.
    void Rebase(double setpoint) { previous_setpoint_ = setpoint; }

    // A setpoint is a whole number of counts: the count nearest to a point of the reach is in
    // reach, though it may lie up to half a count beyond an edge that falls between counts
    // (e.g. 30 deg = 523598.78 urad, sent as 523599 by a controller clipped to the edge).
    bool InReach(double setpoint) const {
        const double half_count = 0.5 * setpoint_quantum_;
        return setpoint >= limits_.min_position - half_count &&
               setpoint <= limits_.max_position + half_count;
    }
    double Position() const { return position_; }
    double Velocity() const { return velocity_; }

  private:
    void Advance(double velocity, double dt);

    AxisLimits limits_;
    double position_;
    double velocity_ = 0.0;
    double previous_setpoint_;
    double setpoint_quantum_;
};

}  // namespace sistr::rig
