#include "sistr/rig/workspace_mapping.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "limit_checks.hpp"
#include "limit_clipping.hpp"
#include "sistr/core/error.hpp"

namespace sistr::rig {
namespace {

void ValidateMapping(const WorkspaceMapping& mapping) {
    if (!std::isfinite(mapping.scale) || !(mapping.scale > 0.0)) {
        std::ostringstream msg;
        msg << "workspace mapping: scale must be a finite number > 0 (got " << mapping.scale << ")";
        throw Error(msg.str());
    }
    for (Axis axis : kAllAxes) {
        if (!std::isfinite(mapping.offset[axis])) {
            throw Error("workspace mapping: offset " + std::string(AxisName(axis)) +
                        " is not finite");
        }
    }
}

// Geometric scaling: the sensor sees the aircraft's path shrunk about the aircraft frame's
// origin, with the same attitude at the same times. Angles are never scaled (a scaled angle
// would point the sensor somewhere the aircraft never looked).
Pose MapPose(const Pose& aircraft, const WorkspaceMapping& mapping) {
    Pose world;
    for (Axis axis : kAllAxes) {
        const double factor = IsAngular(axis) ? 1.0 : mapping.scale;
        world[axis] = mapping.offset[axis] + factor * aircraft[axis];
    }
    return world;
}

}  // namespace

bool MappedTrajectory::Flyable() const {
    return std::all_of(violations.begin(), violations.end(),
                       [](const LimitViolation& v) { return v.clipped; });
}

MappedTrajectory MapToWorkspace(const Trajectory& aircraft_poses, const WorkspaceMapping& mapping,
                                const RigLimits& limits) {
    ValidateMapping(mapping);
    detail::ValidateLimits(limits);
    if (aircraft_poses.empty()) throw Error("aircraft trajectory: no samples to map");
    detail::ValidateTrajectory(aircraft_poses, "aircraft trajectory");

    MappedTrajectory mapped;
    mapped.setpoints.reserve(aircraft_poses.size());
    for (const TimedPose& sample : aircraft_poses) {
        mapped.setpoints.push_back({sample.t, MapPose(sample.pose, mapping)});
    }
    mapped.violations = CheckTrajectory(mapped.setpoints, limits);
    if (!mapping.clip || mapped.violations.empty()) return mapped;

    mapped.setpoints = detail::ClipToLimits(mapped.setpoints, limits);
    for (LimitViolation& v : mapped.violations) v.clipped = true;
    // Clipping is meant to leave nothing; anything it could not fix is reported as unflyable
    // rather than trusted.
    for (const LimitViolation& left : CheckTrajectory(mapped.setpoints, limits)) {
        mapped.violations.push_back(left);
    }
    return mapped;
}

}  // namespace sistr::rig
