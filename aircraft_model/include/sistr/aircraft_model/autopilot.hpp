#pragma once
// Inner-loop autopilot (docs/aircraft-model.md): turns a commanded velocity and heading into
// stick inputs for RotorcraftDynamics, as the SR100's own flight computer does for its base
// station's waypoints.
//
//   a_cmd     = K_v e + K_i * integral(e) + R D R^T v_cmd / m,   e = v_cmd - v
//               (velocity PI, integrating only small e, + feed-forward of the drag at the
//               commanded velocity), limited to what the tilt and thrust range can deliver
//   f         = m (a_cmd + g e_z)                 (thrust vector, weight feed-forward)
//   f_h       = Rz(-yaw) f                        (in the heading frame)
//   roll_cmd  = asin(-f_h.y / |f|), pitch_cmd = atan2(f_h.x, f_h.z)  (thrust along body z)
//   collective = |f| / T_max,  cyclic = angle_cmd / tilt_max
//   pedal     = (K_psi wrap(yaw_cmd - yaw) + yaw_rate_ff) / r_max
//
// ArrivalVelocity is the outer position loop used for waypoints: towards the target at the
// leg's speed, slowing so that it can stop with a bounded deceleration, and finally
// proportional to the remaining distance.
#include <Eigen/Core>

#include "sistr/aircraft_model/flight_plan.hpp"
#include "sistr/aircraft_model/rotorcraft_dynamics.hpp"
#include "sistr/aircraft_model/rotorcraft_params.hpp"

namespace sistr::aircraft {

struct AutopilotGains {
    // Velocity PI: loop gain (K_v s + K_i) / (s^2 (tau_att s + 1)) crosses over near 2 rad/s,
    // half the 4 rad/s attitude pole, for about 55 deg of phase margin; the drag feed-forward
    // leaves the integral only model error to remove.
    double velocity_p_per_s = 2.0;
    double velocity_i_per_s2 = 0.5;
    double integral_limit_mps2 = 2.0;        // anti-windup bound on the integral term, per axis
    double integral_active_error_mps = 0.3;  // integrate only velocity errors below this
    double yaw_p_per_s = 2.0;
    double position_p_per_s = 0.8;           // final approach: v = K_p * distance
    double arrival_deceleration_mps2 = 1.0;  // v = sqrt(2 a d): can stop within d
    double max_vertical_accel_mps2 = 3.0;    // climb/descent acceleration limit
};

struct VelocityTarget {
    Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();  // local frame
    double yaw_rad = 0.0;                                    // heading to hold
    double yaw_rate_radps = 0.0;                             // heading-rate feed-forward
};

class Autopilot {
  public:
    explicit Autopilot(const RotorcraftParams& params, const AutopilotGains& gains = {});

    // Sticks for the next dt_s > 0 (the integral advances by dt_s).
    StickInputs Update(const RotorcraftState& state, const VelocityTarget& target, double dt_s);
    void Reset() { integral_mps_ = Eigen::Vector3d::Zero(); }

    // The velocity to fly now towards target_m at up to speed_mps > 0 with a smooth arrival.
    Eigen::Vector3d ArrivalVelocity(const Eigen::Vector3d& position_m,
                                    const Eigen::Vector3d& target_m, double speed_mps) const;

  private:
    RotorcraftParams params_;
    AutopilotGains gains_;
    Eigen::Vector3d integral_mps_ = Eigen::Vector3d::Zero();  // integral of velocity error
};

}  // namespace sistr::aircraft
