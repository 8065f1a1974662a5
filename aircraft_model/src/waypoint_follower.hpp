#pragma once
// Waypoint sequencing on top of the Autopilot: fly towards each waypoint at its speed with a
// smooth arrival, count it reached inside kArrivalRadiusM at below kArrivalSpeedMps, hover on it
// for hold_s, then take the next. After the last one it keeps hovering there.
#include <cstddef>
#include <vector>

#include "sistr/aircraft_model/autopilot.hpp"
#include "sistr/aircraft_model/flight_plan.hpp"

namespace sistr::aircraft {

class WaypointFollower {
  public:
    static constexpr double kArrivalRadiusM = 0.2;
    static constexpr double kArrivalSpeedMps = 0.3;
    // The velocity target changes no faster than this at leg starts and turns, so the attitude
    // (and the rig's wrist axes playing it back) ramps instead of stepping to full tilt.
    static constexpr double kTargetAccelerationMps2 =
        1.5;  // above the 1 m/s^2 arrival deceleration

    WaypointFollower(const std::vector<Waypoint>& waypoints, const RotorcraftParams& params,
                     const Eigen::Vector3d& start_position_m);

    // Sticks for [t_s, t_s + dt_s). Throws sistr::Error if the current waypoint is not reached
    // within its time bound, 10 x the straight-line time at its speed + 30 s.
    StickInputs Update(double t_s, const RotorcraftState& state, double dt_s);
    bool Finished() const { return finished_; }

  private:
    void StartLeg(double t_s, const Eigen::Vector3d& from_m);

    std::vector<Waypoint> waypoints_;
    Autopilot autopilot_;
    std::size_t index_ = 0;
    double deadline_s_ = 0.0;
    double arrived_at_s_ = -1.0;  // < 0 while on the way
    bool finished_ = false;
    Eigen::Vector3d target_velocity_mps_ = Eigen::Vector3d::Zero();
};

}  // namespace sistr::aircraft
