#pragma once
// The vocabulary of a diagnosis (spec section 6): the twelve effects a rig is known for, each
// with its own parameter struct (units in the field names; angles in radians unless _deg), spec
// 6.1's `empirical` (a fitted term on one variable for physics outside the table), and the two
// channels a region is found in. The spec's names, which the JSON carries, come from one
// table in effect.cpp (read back by EffectFromName, ChannelFromName); a parameter's JSON key is
// its field's name in that file's field table, which both reads and sets the values.
#include <optional>
#include <string>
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
    kEmpirical,  // spec 6.1: not a named cause, a fitted term (EmpiricalParams)
};
inline constexpr int kNamedEffectCount = 12;  // the spec's table
inline constexpr int kEffectCount = 13;       // and `empirical`

// Spec 6.1's variables an unexplained region's residuals are set against (`correlates`), and an
// empirical term's variable.
enum class ResidualVariable {
    kRangeM,    // the predicted (true) range
    kBeam,      // beam index
    kTimeS,     // scan time
    kSpeedMps,  // carriage speed (encoders)
    kX,
    kY,
    kZ,  // carriage position (encoders, m)
    kRoll,
    kPitch,
    kYaw,           // carriage rotation (encoders, rad)
    kIncidenceDeg,  // angle between the beam and the normal of the surface it hits
};
inline constexpr int kResidualVariableCount = 11;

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

// Spec 6.1: measured = model + g(variable) on the region's returns (scans t0-t1, beams
// beam0-beam1), g a smooth function fitted to the residual (its `form` says which). A fitted term,
// not a physical cause: it says what the misfit depends on, not why.
struct EmpiricalParams {
    ResidualVariable variable = ResidualVariable::kRangeM;
    std::string form;                 // e.g. "Fourier series in beam, period 20 beams, 1 harmonic"
    int basis_size = 0;               // parameters fitted (the BIC's k), the constant included
    double explained_fraction = 0.0;  // of the region's residual variance, held out
    double rms_m = 0.0;               // the term's rms over the region's returns
    double t0 = 0.0, t1 = 0.0;
    int beam0 = 0, beam1 = 0;
};

using EffectParams =
    std::variant<ObscurantParams, DownwashClearingParams, RangeBiasParams, RangeScaleParams,
                 WarmupDriftParams, NoiseLevelParams, MountMisalignmentParams, PoseLatencyParams,
                 MixedPixelsParams, ServoLagParams, VelocityLimitParams, StictionParams,
                 EmpiricalParams>;

std::string_view EffectName(Effect effect);  // "obscurant" ... "stiction", "empirical"
std::optional<Effect> EffectFromName(std::string_view name);
std::string_view VariableName(ResidualVariable variable);  // "range_m" ... "incidence_deg"
std::optional<ResidualVariable> VariableFromName(std::string_view name);
std::string_view ChannelName(Channel channel);  // "scans", "gantry"
std::optional<Channel> ChannelFromName(std::string_view name);

Effect EffectOf(const EffectParams& params);
std::optional<Axis> AxisOf(const EffectParams& params);  // the gantry effects'

// An effect's numeric parameters (the axis and the text ones apart), in the order the JSON
// writes them.
struct ParamValue {
    std::string_view key;  // the JSON key: the field's name
    double value = 0.0;
    bool integer = false;  // written as a whole number (beams)
};
std::vector<ParamValue> ParamValues(const EffectParams& params);

// An effect's text parameters (empirical's `variable` and `form`), written before the numbers.
struct TextValue {
    std::string_view key;
    std::string value;
    std::vector<std::string_view> choices;  // the names accepted; empty: any text
};
std::vector<TextValue> TextValues(const EffectParams& params);

// For a reader: the effect's struct with every parameter 0 (and axis x), whose ParamValues are
// the keys to read; SetParamValue sets the one under `key` (ParamValue::key; a whole-number one
// rounded to the nearest) and is false when the effect has no parameter of that key; SetTextValue
// likewise for a text parameter, false too for a value outside its choices; SetAxis sets a gantry
// effect's axis and is false for the others.
EffectParams DefaultParams(Effect effect);
bool SetParamValue(EffectParams& params, std::string_view key, double value);
bool SetTextValue(EffectParams& params, std::string_view key, std::string_view value);
bool SetAxis(EffectParams& params, Axis axis);

}  // namespace sistr::diagnose
