#pragma once
// What the SISTR gantry can do, per axis: the carriage's reach inside the 19 x 18 x 20 ft
// enclosure (world frame W of the recording format, metres / radians), the seed paper's Table 1
// velocity ranges, and accelerations we assume (the paper gives none; see docs/rig.md).
#include <array>

#include "sistr/core/axis.hpp"

namespace sistr::rig {

struct AxisLimits {
    double min_position = 0.0;      // m or rad
    double max_position = 0.0;      // m or rad
    double min_speed = 0.0;         // m/s or rad/s: commanded motion slower than this does not move
    double max_speed = 0.0;         // m/s or rad/s
    double max_acceleration = 0.0;  // m/s^2 or rad/s^2
};

struct RigLimits {
    std::array<AxisLimits, kAxisCount> axes{};

    const AxisLimits& operator[](Axis axis) const { return axes[Index(axis)]; }
    AxisLimits& operator[](Axis axis) { return axes[Index(axis)]; }

    // The SISTR facility: Table 1 for x, y, z; documented assumptions for the wrist axes.
    static RigLimits Sistr();
};

}  // namespace sistr::rig
