#pragma once
// The vocabulary of a diagnosis (spec section 6): the twelve effects a rig is known for, each
// with its own parameter struct (units in the field names; angles in radians unless _deg), and
// the two channels a region is found in. The spec's names, which the JSON carries, come from one
// table in effect.cpp (read back by EffectFromName, ChannelFromName); a parameter's JSON key is
// its field's name in that file's field table, which both reads and sets the values.
#include <optional>
#include <string_view>
#include <variant>
#include <vector>

#include "sistr/core/axis.hpp"

namespace sistr::diagnose {

enum class Channel { kScans, kGantry };
inline constexpr int kChannelCount = 2;

// In the order of the spec's table (and of EffectParams' alternatives).
enum class Effect {
    kObscurant,
    kDownwashClearing,
    kRangeBias,
    kRangeScale,
    kWarmupDrift,
    kNoiseLevel,
    kMountMisalignment,
    kPoseLatency,
    kMixedPixels,
    kServoLag,
    kVelocityLimit,
    kStiction,
};
inline constexpr int kEffectCount = 12;

// Smoke in the beams from t0 to t1 (s), beams beam0-beam1.
struct ObscurantParams {
    double visibility_m = 0.0;
    double t0 = 0.0, t1 = 0.0;
    int beam0 = 0, beam1 = 0;
};
// A clear sector within half_angle_deg of the middle beam, inside the obscurant before it.
struct DownwashClearingParams {
    double half_angle_deg = 0.0;
};
struct RangeBiasParams {  // measured = true + bias
    double bias_m = 0.0;
};
struct RangeScaleParams {  // measured = (1 + scale) * true
    double scale = 0.0;
};
struct WarmupDriftParams {  // measured = true + amplitude * exp(-t / time_constant)
    double amplitude_m = 0.0;
    double time_constant_s = 0.0;
};
struct NoiseLevelParams {
    double sd_m = 0.0;
};
// True mount rotation = declared rotation * R(roll, pitch, yaw).
struct MountMisalignmentParams {
    double roll = 0.0, pitch = 0.0, yaw = 0.0;
};
struct PoseLatencyParams {  // scan timestamp = true time of the scan + latency
    double latency_s = 0.0;
};
struct MixedPixelsParams {  // the beam footprint's full angle
    double beam_divergence_rad = 0.0;
};
struct ServoLagParams {  // first-order lag from setpoint to encoder
    Axis axis = Axis::kX;
    double time_constant_s = 0.0;
};
struct VelocityLimitParams {  // the axis moves no faster than v_max (m/s or rad/s)
    Axis axis = Axis::kX;
    double v_max = 0.0;
};
struct StictionParams {  // commanded motion slower than v_min (m/s or rad/s) does not move it
    Axis axis = Axis::kX;
    double v_min = 0.0;
};

using EffectParams =
    std::variant<ObscurantParams, DownwashClearingParams, RangeBiasParams, RangeScaleParams,
                 WarmupDriftParams, NoiseLevelParams, MountMisalignmentParams, PoseLatencyParams,
                 MixedPixelsParams, ServoLagParams, VelocityLimitParams, StictionParams>;

std::string_view EffectName(Effect effect);  // "obscurant" ... "stiction"
std::optional<Effect> EffectFromName(std::string_view name);
std::string_view ChannelName(Channel channel);  // "scans", "gantry"
std::optional<Channel> ChannelFromName(std::string_view name);

Effect EffectOf(const EffectParams& params);
std::optional<Axis> AxisOf(const EffectParams& params);  // the gantry effects'

// An effect's numeric parameters (the axis apart), in the order the JSON writes them.
struct ParamValue {
    std::string_view key;  // the JSON key: the field's name
    double value = 0.0;
    bool integer = false;  // written as a whole number (beams)
};
std::vector<ParamValue> ParamValues(const EffectParams& params);

// For a reader: the effect's struct with every parameter 0 (and axis x), whose ParamValues are
// the keys to read; SetParamValue sets the one under `key` (ParamValue::key; a whole-number one
// rounded to the nearest) and is false when the effect has no parameter of that key; SetAxis
// sets a gantry effect's axis and is false for the others.
EffectParams DefaultParams(Effect effect);
bool SetParamValue(EffectParams& params, std::string_view key, double value);
bool SetAxis(EffectParams& params, Axis axis);

}  // namespace sistr::diagnose
