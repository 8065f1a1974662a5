// The names of spec section 6 and 6.1 (one table per enum) and each parameter struct's field
// table.
#include "sistr/diagnose/effect.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <concepts>
#include <string>
#include <type_traits>
#include <utility>

namespace sistr::diagnose {
namespace {

// Indexed by Effect; the spec's fixed names.
constexpr std::array<std::string_view, kEffectCount> kEffectNames = {
    "obscurant",      "downwash_clearing",  "range_bias",   "range_scale",  "warmup_drift",
    "noise_level",    "mount_misalignment", "pose_latency", "mixed_pixels", "servo_lag",
    "velocity_limit", "stiction",           "empirical"};

// Indexed by ResidualVariable; spec 6.1's names.
constexpr std::array<std::string_view, kResidualVariableCount> kVariableNames = {
    "range_m", "beam",  "time_s", "speed_mps",    "x", "y", "z",
    "roll",    "pitch", "yaw",    "incidence_deg"};

// Indexed by Channel.
constexpr std::array<std::string_view, kChannelCount> kChannelNames = {"scans", "gantry"};

static_assert(std::variant_size_v<EffectParams> == kEffectCount,
              "one parameter struct per effect, in Effect's order");

// Each struct's fields under their JSON keys, in the order the diagnosis has always written them
// (alphabetical: the parameters were a sorted map before they were typed): the one table that
// ParamValues reads and SetParamValue writes through. `field(key, member)` is called per field;
// an integer member is a whole-number parameter (beams); a text member (std::string, or a
// ResidualVariable written as its name) is a text parameter.
template <typename P, typename Params>
concept IsParams = std::same_as<std::remove_const_t<P>, Params>;

void Fields(IsParams<ObscurantParams> auto& p, auto&& field) {
    field("beam0", p.beam0);
    field("beam1", p.beam1);
    field("t0", p.t0);
    field("t1", p.t1);
    field("visibility_m", p.visibility_m);
}
void Fields(IsParams<DownwashClearingParams> auto& p, auto&& field) {
    field("half_angle_deg", p.half_angle_deg);
}
void Fields(IsParams<RangeBiasParams> auto& p, auto&& field) { field("bias_m", p.bias_m); }
void Fields(IsParams<RangeScaleParams> auto& p, auto&& field) { field("scale", p.scale); }
void Fields(IsParams<WarmupDriftParams> auto& p, auto&& field) {
    field("amplitude_m", p.amplitude_m);
    field("time_constant_s", p.time_constant_s);
}
void Fields(IsParams<NoiseLevelParams> auto& p, auto&& field) { field("sd_m", p.sd_m); }
void Fields(IsParams<MountMisalignmentParams> auto& p, auto&& field) {
    field("pitch", p.pitch);
    field("roll", p.roll);
    field("yaw", p.yaw);
}
void Fields(IsParams<PoseLatencyParams> auto& p, auto&& field) { field("latency_s", p.latency_s); }
void Fields(IsParams<MixedPixelsParams> auto& p, auto&& field) {
    field("beam_divergence_rad", p.beam_divergence_rad);
}
void Fields(IsParams<ServoLagParams> auto& p, auto&& field) {
    field("time_constant_s", p.time_constant_s);
}
void Fields(IsParams<VelocityLimitParams> auto& p, auto&& field) { field("v_max", p.v_max); }
void Fields(IsParams<StictionParams> auto& p, auto&& field) { field("v_min", p.v_min); }
// Spec 6.1's two text keys first, as its example writes them.
void Fields(IsParams<EmpiricalParams> auto& p, auto&& field) {
    field("variable", p.variable);
    field("form", p.form);
    field("basis_size", p.basis_size);
    field("beam0", p.beam0);
    field("beam1", p.beam1);
    field("explained_fraction", p.explained_fraction);
    field("rms_m", p.rms_m);
    field("t0", p.t0);
    field("t1", p.t1);
}

template <typename T>
concept NumericField = std::is_arithmetic_v<T>;

// EffectParams' alternative `index`, value-initialised.
template <std::size_t... I>
EffectParams DefaultAlternative(std::size_t index, std::index_sequence<I...>) {
    constexpr std::array<EffectParams (*)(), sizeof...(I)> kMake = {
        [] { return EffectParams(std::in_place_index<I>); }...};
    return kMake[index]();
}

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

std::string_view VariableName(ResidualVariable variable) {
    const auto i = static_cast<std::size_t>(variable);
    assert(i < kVariableNames.size());
    return kVariableNames[i];
}

std::optional<ResidualVariable> VariableFromName(std::string_view name) {
    for (std::size_t i = 0; i < kVariableNames.size(); ++i) {
        if (kVariableNames[i] == name) return static_cast<ResidualVariable>(i);
    }
    return std::nullopt;
}

std::string_view ChannelName(Channel channel) {
    const auto i = static_cast<std::size_t>(channel);
    assert(i < kChannelNames.size());
    return kChannelNames[i];
}

std::optional<Channel> ChannelFromName(std::string_view name) {
    for (std::size_t i = 0; i < kChannelNames.size(); ++i) {
        if (kChannelNames[i] == name) return static_cast<Channel>(i);
    }
    return std::nullopt;
}

Effect EffectOf(const EffectParams& params) { return static_cast<Effect>(params.index()); }

std::optional<Axis> AxisOf(const EffectParams& params) {
    if (const auto* p = std::get_if<ServoLagParams>(&params)) return p->axis;
    if (const auto* p = std::get_if<VelocityLimitParams>(&params)) return p->axis;
    if (const auto* p = std::get_if<StictionParams>(&params)) return p->axis;
    return std::nullopt;
}

std::vector<ParamValue> ParamValues(const EffectParams& params) {
    std::vector<ParamValue> values;
    std::visit(
        [&](const auto& p) {
            Fields(p, [&](std::string_view key, const auto& member) {
                using T = std::remove_cvref_t<decltype(member)>;
                if constexpr (NumericField<T>)
                    values.push_back({key, static_cast<double>(member), std::is_integral_v<T>});
            });
        },
        params);
    return values;
}

std::vector<TextValue> TextValues(const EffectParams& params) {
    std::vector<TextValue> values;
    std::visit(
        [&](const auto& p) {
            Fields(p, [&](std::string_view key, const auto& member) {
                using T = std::remove_cvref_t<decltype(member)>;
                if constexpr (std::is_same_v<T, std::string>) {
                    values.push_back({key, member, {}});
                } else if constexpr (std::is_same_v<T, ResidualVariable>) {
                    values.push_back({key,
                                      std::string(VariableName(member)),
                                      {kVariableNames.begin(), kVariableNames.end()}});
                }
            });
        },
        params);
    return values;
}

EffectParams DefaultParams(Effect effect) {
    const auto i = static_cast<std::size_t>(effect);
    assert(i < std::variant_size_v<EffectParams>);
    return DefaultAlternative(i, std::make_index_sequence<std::variant_size_v<EffectParams>>{});
}

bool SetParamValue(EffectParams& params, std::string_view key, double value) {
    bool found = false;
    std::visit(
        [&](auto& p) {
            Fields(p, [&](std::string_view field_key, auto& member) {
                if (field_key != key) return;
                using T = std::remove_cvref_t<decltype(member)>;
                if constexpr (std::is_integral_v<T>) {
                    member = static_cast<T>(std::llround(value));
                    found = true;
                } else if constexpr (NumericField<T>) {
                    member = value;
                    found = true;
                }
            });
        },
        params);
    return found;
}

bool SetTextValue(EffectParams& params, std::string_view key, std::string_view value) {
    bool set = false;
    std::visit(
        [&](auto& p) {
            Fields(p, [&](std::string_view field_key, auto& member) {
                if (field_key != key) return;
                using T = std::remove_cvref_t<decltype(member)>;
                if constexpr (std::is_same_v<T, std::string>) {
                    member = value;
                    set = true;
                } else if constexpr (std::is_same_v<T, ResidualVariable>) {
                    if (const std::optional<ResidualVariable> v = VariableFromName(value)) {
                        member = *v;
                        set = true;
                    }
                }
            });
        },
        params);
    return set;
}

bool SetAxis(EffectParams& params, Axis axis) {
    return std::visit(
        [&](auto& p) {
            if constexpr (requires { p.axis; }) {
                p.axis = axis;
                return true;
            } else {
                return false;
            }
        },
        params);
}

}  // namespace sistr::diagnose
