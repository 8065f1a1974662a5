// The effect names are the spec's (section 6's table, fixed, and 6.1's `empirical`), each read
// back to its effect, and the JSON keys of each parameter struct are the spec's parameter names
// for it, each set through the same table as it is read.
#include "sistr/diagnose/effect.hpp"

#include <gtest/gtest.h>

#include <string>
#include <variant>
#include <vector>

namespace sistr::diagnose {
namespace {

TEST(DiagnoseEffect, EveryEffectHasTheSpecsNameAndIsReadBackFromIt) {
    // docs/recording-format.md section 6, in the table's order.
    const char* spec[] = {"obscurant",    "downwash_clearing", "range_bias",         "range_scale",
                          "warmup_drift", "noise_level",       "mount_misalignment", "pose_latency",
                          "mixed_pixels", "servo_lag",         "velocity_limit",     "stiction"};
    for (int i = 0; i < kNamedEffectCount; ++i) {
        const auto effect = static_cast<Effect>(i);
        EXPECT_EQ(EffectName(effect), spec[i]);
        EXPECT_EQ(EffectFromName(spec[i]), effect) << spec[i];
    }
    EXPECT_EQ(kNamedEffectCount, 12);
    EXPECT_EQ(EffectName(Effect::kEmpirical), "empirical");
    EXPECT_EQ(EffectFromName("empirical"), Effect::kEmpirical);
    EXPECT_EQ(EffectOf(EmpiricalParams{}), Effect::kEmpirical);
    EXPECT_EQ(EffectFromName("Empirical"), std::nullopt);
    EXPECT_EQ(ChannelName(Channel::kScans), "scans");
    EXPECT_EQ(ChannelName(Channel::kGantry), "gantry");
    EXPECT_EQ(ChannelFromName("scans"), Channel::kScans);
    EXPECT_EQ(ChannelFromName("gantry"), Channel::kGantry);
    EXPECT_EQ(ChannelFromName("lidar"), std::nullopt);
}

// Spec 6.1's variables, in its order.
TEST(DiagnoseEffect, EveryResidualVariableHasTheSpecsNameAndIsReadBackFromIt) {
    const char* spec[] = {"range_m", "beam",  "time_s", "speed_mps",    "x", "y", "z",
                          "roll",    "pitch", "yaw",    "incidence_deg"};
    for (int i = 0; i < kResidualVariableCount; ++i) {
        const auto v = static_cast<ResidualVariable>(i);
        EXPECT_EQ(VariableName(v), spec[i]);
        EXPECT_EQ(VariableFromName(spec[i]), v) << spec[i];
    }
    EXPECT_EQ(VariableFromName("range"), std::nullopt);
}

// Spec 6.1's `variable` and `form` are text: they are not numbers, and the variable takes only
// the names of the table.
TEST(DiagnoseEffect, AnEmpiricalTermsVariableAndFormAreItsTextParameters) {
    EffectParams p = DefaultParams(Effect::kEmpirical);
    ASSERT_EQ(TextValues(p).size(), 2u);
    EXPECT_EQ(TextValues(p)[0].key, "variable");
    EXPECT_EQ(TextValues(p)[0].value, "range_m");
    EXPECT_EQ(TextValues(p)[0].choices.size(), static_cast<std::size_t>(kResidualVariableCount));
    EXPECT_EQ(TextValues(p)[1].key, "form");
    EXPECT_TRUE(TextValues(p)[1].choices.empty());
    EXPECT_TRUE(SetTextValue(p, "variable", "beam"));
    EXPECT_TRUE(SetTextValue(p, "form", "cubic spline in beam, 2 interior knots"));
    EXPECT_FALSE(SetTextValue(p, "variable", "beams"));
    EXPECT_FALSE(SetTextValue(p, "rms_m", "0.1"));
    EXPECT_FALSE(SetParamValue(p, "form", 1.0));
    const auto& e = std::get<EmpiricalParams>(p);
    EXPECT_EQ(e.variable, ResidualVariable::kBeam);
    EXPECT_EQ(e.form, "cubic spline in beam, 2 interior knots");
    using K = std::vector<std::string>;
    std::vector<std::string> keys;
    for (const ParamValue& v : ParamValues(p)) keys.emplace_back(v.key);
    EXPECT_EQ(keys, (K{"basis_size", "beam0", "beam1", "explained_fraction", "rms_m", "t0", "t1"}));
    EXPECT_TRUE(TextValues(RangeBiasParams{}).empty());
}

std::vector<std::string> Keys(const EffectParams& p) {
    std::vector<std::string> keys;
    for (const ParamValue& v : ParamValues(p)) keys.emplace_back(v.key);
    return keys;
}

TEST(DiagnoseEffect, TheParameterKeysAreTheSpecsNamesAndTheBeamsAreWholeNumbers) {
    using K = std::vector<std::string>;
    const EffectParams smoke = ObscurantParams{14.2, 12.1, 19.4, 122, 238};
    EXPECT_EQ(Keys(smoke), (K{"beam0", "beam1", "t0", "t1", "visibility_m"}));
    EXPECT_TRUE(ParamValues(smoke)[0].integer);
    EXPECT_DOUBLE_EQ(ParamValues(smoke)[1].value, 238.0);
    EXPECT_FALSE(ParamValues(smoke)[4].integer);
    EXPECT_EQ(Keys(MountMisalignmentParams{}), (K{"pitch", "roll", "yaw"}));
    EXPECT_EQ(Keys(WarmupDriftParams{}), (K{"amplitude_m", "time_constant_s"}));
    EXPECT_EQ(Keys(MixedPixelsParams{}), (K{"beam_divergence_rad"}));
    const EffectParams lag = ServoLagParams{Axis::kPitch, 0.1};
    EXPECT_EQ(Keys(lag), (K{"time_constant_s"}));
    EXPECT_EQ(EffectOf(lag), Effect::kServoLag);
    EXPECT_EQ(AxisOf(lag), Axis::kPitch);
    EXPECT_EQ(AxisOf(RangeBiasParams{0.01}), std::nullopt);
}

TEST(DiagnoseEffect, EveryParameterIsSetUnderItsKeyAndReadBackUnderIt) {
    for (int i = 0; i < kEffectCount; ++i) {
        const auto effect = static_cast<Effect>(i);
        EffectParams p = DefaultParams(effect);
        EXPECT_EQ(EffectOf(p), effect);
        const std::vector<ParamValue> zero = ParamValues(p);
        for (std::size_t k = 0; k < zero.size(); ++k) {
            EXPECT_EQ(zero[k].value, 0.0) << EffectName(effect) << " " << zero[k].key;
            EXPECT_TRUE(SetParamValue(p, zero[k].key, 10.0 * static_cast<double>(k) + 1.25));
        }
        const std::vector<ParamValue> set = ParamValues(p);
        ASSERT_EQ(set.size(), zero.size());
        for (std::size_t k = 0; k < set.size(); ++k) {
            EXPECT_EQ(set[k].key, zero[k].key);
            // A whole-number parameter takes the nearest whole number.
            const double expected = 10.0 * static_cast<double>(k) + (set[k].integer ? 1.0 : 1.25);
            EXPECT_EQ(set[k].value, expected) << EffectName(effect) << " " << set[k].key;
        }
        EXPECT_FALSE(SetParamValue(p, "no_such_key", 1.0));
    }
}

TEST(DiagnoseEffect, SettingAParameterWritesTheStructsFieldOfThatName) {
    EffectParams smoke = DefaultParams(Effect::kObscurant);
    EXPECT_TRUE(SetParamValue(smoke, "beam1", 237.6));
    EXPECT_TRUE(SetParamValue(smoke, "visibility_m", 14.2));
    EXPECT_EQ(std::get<ObscurantParams>(smoke).beam1, 238);
    EXPECT_EQ(std::get<ObscurantParams>(smoke).visibility_m, 14.2);
    EXPECT_EQ(std::get<ObscurantParams>(smoke).beam0, 0);
    EffectParams mount = DefaultParams(Effect::kMountMisalignment);
    EXPECT_TRUE(SetParamValue(mount, "yaw", 0.0035));
    EXPECT_EQ(std::get<MountMisalignmentParams>(mount).yaw, 0.0035);
    EXPECT_EQ(std::get<MountMisalignmentParams>(mount).pitch, 0.0);
}

TEST(DiagnoseEffect, OnlyTheGantryEffectsTakeAnAxis) {
    for (const Effect effect : {Effect::kServoLag, Effect::kVelocityLimit, Effect::kStiction}) {
        EffectParams p = DefaultParams(effect);
        EXPECT_TRUE(SetAxis(p, Axis::kYaw)) << EffectName(effect);
        EXPECT_EQ(AxisOf(p), Axis::kYaw);
    }
    EffectParams bias = DefaultParams(Effect::kRangeBias);
    EXPECT_FALSE(SetAxis(bias, Axis::kYaw));
    EXPECT_EQ(AxisOf(bias), std::nullopt);
}

}  // namespace
}  // namespace sistr::diagnose
