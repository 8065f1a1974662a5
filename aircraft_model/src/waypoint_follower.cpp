#include "waypoint_follower.hpp"

#include <cassert>
#include <sstream>

#include "sistr/core/error.hpp"

namespace sistr::aircraft {

WaypointFollower::WaypointFollower(const std::vector<Waypoint>& waypoints,
                                   const RotorcraftParams& params,
                                   const Eigen::Vector3d& start_position_m)
    : waypoints_(waypoints), autopilot_(params) {
    assert(!waypoints_.empty());
    StartLeg(0.0, start_position_m);
}

void WaypointFollower::StartLeg(double t_s, const Eigen::Vector3d& from_m) {
    const Waypoint& w = waypoints_[index_];
    const double straight_line_s = (w.position_m - from_m).norm() / w.speed_mps;
    deadline_s_ = t_s + 10.0 * straight_line_s + 30.0;
    arrived_at_s_ = -1.0;
}

StickInputs WaypointFollower::Update(double t_s, const RotorcraftState& state, double dt_s) {
    const Waypoint& w = waypoints_[index_];
    if (!finished_) {
        const double distance = (w.position_m - state.position_m).norm();
        if (arrived_at_s_ < 0.0 && distance < kArrivalRadiusM &&
            state.velocity_mps.norm() < kArrivalSpeedMps) {
            arrived_at_s_ = t_s;
        }
        if (arrived_at_s_ < 0.0 && t_s > deadline_s_) {
            std::ostringstream message;
            message << "waypoints[" << index_ << "] not reached within " << deadline_s_
                    << " s of flight: still " << distance << " m away";
            throw Error(message.str());
        }
        if (arrived_at_s_ >= 0.0 && t_s - arrived_at_s_ >= w.hold_s) {
            if (index_ + 1 < waypoints_.size()) {
                ++index_;
                StartLeg(t_s, w.position_m);
                return Update(t_s, state, dt_s);
            }
            finished_ = true;
        }
    }
    const Eigen::Vector3d wanted =
        autopilot_.ArrivalVelocity(state.position_m, w.position_m, w.speed_mps);
    // Speeding up and turning are ramped; slowing down along the way is not (the arrival profile
    // already limits the deceleration, and lagging it would overshoot the waypoint).
    const bool slowing =
        wanted.norm() <= target_velocity_mps_.norm() &&
        wanted.dot(target_velocity_mps_) >= 0.99 * wanted.norm() * target_velocity_mps_.norm();
    const Eigen::Vector3d change = wanted - target_velocity_mps_;
    const double max_change = kTargetAccelerationMps2 * dt_s;
    if (slowing || change.norm() <= max_change) {
        target_velocity_mps_ = wanted;
    } else {
        target_velocity_mps_ += change * (max_change / change.norm());
    }
    VelocityTarget target;
    target.velocity_mps = target_velocity_mps_;
    target.yaw_rad = w.yaw_rad;
    return autopilot_.Update(state, target, dt_s);
}

}  // namespace sistr::aircraft
