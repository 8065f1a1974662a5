#pragma once
// Planar consistent maps: eq. 2's heading over a longer span of scans. Eq. 2 models the odometry
// as independent errors per step, so over k steps its heading would be sqrt(k) times worse; the
// logs' odometry is often better than that over long spans (FR079: its heading change over 200
// scans disagrees with the loop-closed scan alignment by 3.5 deg sd, where 200 independent steps
// of eq. 2's 0.03 rad would allow 24 deg). So each scan t is also tied to t + span by the
// odometry's heading change (heading_span_cost.hpp), with the sd that the odometry's change over
// that span shows against the current solution (1.4826 x the median absolute deviation): a log
// whose odometry drifts (CSAIL: 8 deg sd) gets a weak term, one whose odometry holds its heading
// a firm one. Nothing here reads a reference.
#include <array>
#include <vector>

#include "pose_math.hpp"

namespace ceres {
class Problem;
}

namespace sistr::mapping {

// The sd of (x_{t+span}.yaw - x_t.yaw) - (y_{t+span}.yaw - y_t.yaw) over t (robust: 1.4826 MAD
// about the median), yaws unwrapped; 0 when there are fewer than span + 1 scans.
double HeadingSpanSd(const std::vector<std::array<double, kPoseSize>>& poses,
                     const std::vector<std::array<double, kPoseSize>>& measured, std::size_t span);

// Adds the heading terms t -> t + span for every t to `problem` (poses' blocks must be in it) with
// the sd HeadingSpanSd gives at the current poses; returns it (0: none added).
double AddHeadingSpanTerms(ceres::Problem& problem,
                           std::vector<std::array<double, kPoseSize>>& poses,
                           const std::vector<std::array<double, kPoseSize>>& measured,
                           std::size_t span);

}  // namespace sistr::mapping
