#pragma once
// The optimiser's pose blocks [x, y, z, roll, pitch, yaw] (pose_math.hpp) as the aligner moves
// them: to a Pose, and the planar motion between two and along one.
#include <array>
#include <cmath>

#include "pair_search.hpp"
#include "pose_math.hpp"
#include "sistr/core/pose.hpp"

namespace sistr::mapping {

using PoseBlock = std::array<double, kPoseSize>;

inline Pose ToPose(const PoseBlock& b) { return Pose{{b[0], b[1], b[2], b[3], b[4], b[5]}}; }

// The planar motion from pose block a to b, in a's frame (yaw unwrapped: b[5] - a[5]).
inline PlanarMotion PlanarMotionBetween(const PoseBlock& a, const PoseBlock& b) {
    const double c = std::cos(a[5]), s = std::sin(a[5]);
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    return {c * dx + s * dy, -s * dx + c * dy, b[5] - a[5]};
}

// Pose block a moved by m in its own frame (planar); z, roll and pitch those of `like`.
inline PoseBlock ComposePlanar(const PoseBlock& a, const PlanarMotion& m, const PoseBlock& like) {
    const double c = std::cos(a[5]), sn = std::sin(a[5]);
    PoseBlock b = like;
    b[0] = a[0] + c * m.x - sn * m.y;
    b[1] = a[1] + sn * m.x + c * m.y;
    b[5] = a[5] + m.yaw;
    return b;
}

}  // namespace sistr::mapping
