#include <array>
#include <cstdio>
#include <string>

#include "sistr/rig/workspace_mapping.hpp"

namespace sistr::rig {
namespace {

std::string Format(const char* format, double value) {
    std::array<char, 64> buffer{};
    std::snprintf(buffer.data(), buffer.size(), format, value);
    return buffer.data();
}

// "0.750 m/s", and for the wrist axes the degrees too, since their limits are set in degrees.
std::string Quantity(double value, Axis axis, std::string_view per_time) {
    std::string text =
        Format("%.3f", value) + " " + std::string(AxisUnit(axis)) + std::string(per_time);
    if (IsAngular(axis)) {
        constexpr double kDegPerRad = 180.0 / 3.14159265358979323846;
        text += " (" + Format("%.1f", value * kDegPerRad) + " deg" + std::string(per_time) + ")";
    }
    return text;
}

// Table 1 of the seed paper gives the translational speeds; the rest are our assumptions.
std::string_view Source(Axis axis, LimitKind kind) {
    const bool from_table_1 = !IsAngular(axis) && (kind == LimitKind::kSpeedAboveMax ||
                                                   kind == LimitKind::kSpeedBelowMin);
    return from_table_1 ? " (Table 1)" : " (assumed, docs/rig.md)";
}

}  // namespace

std::string_view LimitKindName(LimitKind kind) {
    switch (kind) {
        case LimitKind::kPosition:
            return "position";
        case LimitKind::kSpeedAboveMax:
            return "speed_above_max";
        case LimitKind::kSpeedBelowMin:
            return "speed_below_min";
        case LimitKind::kAcceleration:
            return "acceleration";
    }
    return "unknown";
}

std::string LimitViolation::Describe() const {
    std::string text = "t=" + Format("%.2f", t) + " s axis " + std::string(AxisName(axis)) + ": ";
    switch (kind) {
        case LimitKind::kPosition:
            text += "position " + Quantity(value, axis, "") +
                    (value > limit ? " above" : " below") + " the reach " +
                    Quantity(limit, axis, "");
            break;
        case LimitKind::kSpeedAboveMax:
            text += "speed " + Quantity(value, axis, "/s") + " above the maximum " +
                    Quantity(limit, axis, "/s");
            break;
        case LimitKind::kSpeedBelowMin:
            text += "moves at " + Quantity(value, axis, "/s") + ", below the minimum speed " +
                    Quantity(limit, axis, "/s") + std::string(Source(axis, kind)) +
                    "; the rig would not follow";
            break;
        case LimitKind::kAcceleration:
            text += "acceleration " + Quantity(value, axis, "/s^2") + " above the maximum " +
                    Quantity(limit, axis, "/s^2") + std::string(Source(axis, kind));
            break;
    }
    if (clipped) text += " (clipped)";
    return text;
}

}  // namespace sistr::rig
