// The names of spec section 6 (one table) and each parameter struct's field table.
#include "sistr/diagnose/effect.hpp"

#include <array>
#include <cassert>
#include <utility>

namespace sistr::diagnose {
namespace {

// Indexed by Effect; the spec's fixed names.
constexpr std::array<std::string_view, kEffectCount> kEffectNames = {
    "obscurant",    "downwash_clearing", "range_bias",         "range_scale",
    "warmup_drift", "noise_level",       "mount_misalignment", "pose_latency",
    "mixed_pixels", "servo_lag",         "velocity_limit",     "stiction"};

static_assert(std::variant_size_v<EffectParams> == kEffectCount,
              "one parameter struct per effect, in Effect's order");

// Each struct's fields with their JSON keys, in the order the diagnosis has always written them
// (alphabetical: the parameters were a sorted map before they were typed).
std::vector<ParamValue> Fields(const ObscurantParams& p) {
    return {{"beam0", static_cast<double>(p.beam0), true},
            {"beam1", static_cast<double>(p.beam1), true},
            {"t0", p.t0},
            {"t1", p.t1},
            {"visibility_m", p.visibility_m}};
}
std::vector<ParamValue> Fields(const DownwashClearingParams& p) {
    return {{"half_angle_deg", p.half_angle_deg}};
}
std::vector<ParamValue> Fields(const RangeBiasParams& p) { return {{"bias_m", p.bias_m}}; }
std::vector<ParamValue> Fields(const RangeScaleParams& p) { return {{"scale", p.scale}}; }
std::vector<ParamValue> Fields(const WarmupDriftParams& p) {
    return {{"amplitude_m", p.amplitude_m}, {"time_constant_s", p.time_constant_s}};
}
std::vector<ParamValue> Fields(const NoiseLevelParams& p) { return {{"sd_m", p.sd_m}}; }
std::vector<ParamValue> Fields(const MountMisalignmentParams& p) {
    return {{"pitch", p.pitch}, {"roll", p.roll}, {"yaw", p.yaw}};
}
std::vector<ParamValue> Fields(const PoseLatencyParams& p) { return {{"latency_s", p.latency_s}}; }
std::vector<ParamValue> Fields(const MixedPixelsParams& p) {
    return {{"beam_divergence_rad", p.beam_divergence_rad}};
}
std::vector<ParamValue> Fields(const ServoLagParams& p) {
    return {{"time_constant_s", p.time_constant_s}};
}
std::vector<ParamValue> Fields(const VelocityLimitParams& p) { return {{"v_max", p.v_max}}; }
std::vector<ParamValue> Fields(const StictionParams& p) { return {{"v_min", p.v_min}}; }

}  // namespace

std::string_view EffectName(Effect effect) {
    const auto i = static_cast<std::size_t>(effect);
    assert(i < kEffectNames.size());
    return kEffectNames[i];
}

std::optional<Effect> EffectFromName(std::string_view name) {
    for (std::size_t i = 0; i < kEffectNames.size(); ++i) {
        if (kEffectNames[i] == name) return static_cast<Effect>(i);
    }
    return std::nullopt;
}

std::string_view ChannelName(Channel channel) {
    return channel == Channel::kScans ? "scans" : "gantry";
}

Effect EffectOf(const EffectParams& params) { return static_cast<Effect>(params.index()); }

std::optional<Axis> AxisOf(const EffectParams& params) {
    if (const auto* p = std::get_if<ServoLagParams>(&params)) return p->axis;
    if (const auto* p = std::get_if<VelocityLimitParams>(&params)) return p->axis;
    if (const auto* p = std::get_if<StictionParams>(&params)) return p->axis;
    return std::nullopt;
}

std::vector<ParamValue> ParamValues(const EffectParams& params) {
    return std::visit([](const auto& p) { return Fields(p); }, params);
}

}  // namespace sistr::diagnose
