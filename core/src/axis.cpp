#include "sistr/core/axis.hpp"

namespace sistr {
namespace {
constexpr std::array<std::string_view, kAxisCount> kNames = {"x", "y", "z", "roll", "pitch", "yaw"};
}  // namespace

std::string_view AxisName(Axis axis) { return kNames[Index(axis)]; }

std::optional<Axis> AxisFromName(std::string_view name) {
    for (Axis axis : kAllAxes) {
        if (kNames[Index(axis)] == name) return axis;
    }
    return std::nullopt;
}

std::string_view AxisUnit(Axis axis) { return IsAngular(axis) ? "rad" : "m"; }

}  // namespace sistr
