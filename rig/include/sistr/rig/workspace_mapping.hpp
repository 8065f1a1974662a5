#pragma once
// Maps aircraft poses (local frame of the aircraft model, metres / radians) into gantry
// setpoints in the world frame W: geometric scaling (translations times `scale`, angles
// unscaled), then an offset, then optional clipping to the rig's limits. Washout filters are
// deliberately absent: they distort geometry, which a sensor rig must reproduce.
#include <string>
#include <string_view>
#include <vector>

#include "sistr/core/trajectory.hpp"
#include "sistr/rig/rig_limits.hpp"

namespace sistr::rig {

struct WorkspaceMapping {
    double scale = 1.0;  // applied to translations only; must be > 0
    Pose offset;         // world position of the aircraft frame's origin; angles added
    bool clip = false;   // clip to the limits instead of refusing the trajectory
};

enum class LimitKind { kPosition, kSpeedAboveMax, kSpeedBelowMin, kAcceleration };

// "position", "speed_above_max", "speed_below_min", "acceleration": the names used in reports.
std::string_view LimitKindName(LimitKind kind);

// One place where a trajectory leaves what the rig can fly.
struct LimitViolation {
    double t = 0.0;  // s, start of the offending sample or segment
    Axis axis = Axis::kX;
    LimitKind kind = LimitKind::kPosition;
    // The worst offending value of the run: the signed position, or the speed or acceleration
    // magnitude; for kSpeedBelowMin the run's mean speed (path length / duration).
    double value = 0.0;
    double limit = 0.0;    // the limit it breaks (the reach end, max or min speed, max accel)
    bool clipped = false;  // true when the mapping clipped it (the trajectory is then flyable)

    // "t=3.20 s axis z: speed 0.750 m/s above the maximum 0.610 m/s (clipped)"
    std::string Describe() const;
};

struct MappedTrajectory {
    Trajectory setpoints;                    // world frame, same times as the input
    std::vector<LimitViolation> violations;  // every place clipped or not flyable

    // True when no violation remains unclipped.
    bool Flyable() const;
};

// Scale, offset, clip (when asked) and check against the limits. Nothing moves.
MappedTrajectory MapToWorkspace(const Trajectory& aircraft_poses, const WorkspaceMapping& mapping,
                                const RigLimits& limits);

// Check a trajectory already in the world frame (a direct gantry path). Speeds are judged per
// segment between samples: a moving axis slower than its minimum speed cannot be flown.
std::vector<LimitViolation> CheckTrajectory(const Trajectory& setpoints, const RigLimits& limits);

}  // namespace sistr::rig
