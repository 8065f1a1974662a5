// The effect names are the spec's (section 6's table, fixed), each read back to its effect, and
// the JSON keys of each parameter struct are the spec's parameter names for it.
#include "sistr/diagnose/effect.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace sistr::diagnose {
namespace {

TEST(DiagnoseEffect, EveryEffectHasTheSpecsNameAndIsReadBackFromIt) {
    // docs/recording-format.md section 6, in the table's order.
    const char* spec[] = {"obscurant",    "downwash_clearing", "range_bias",         "range_scale",
                          "warmup_drift", "noise_level",       "mount_misalignment", "pose_latency",
                          "mixed_pixels", "servo_lag",         "velocity_limit",     "stiction"};
    for (int i = 0; i < kEffectCount; ++i) {
        const auto effect = static_cast<Effect>(i);
        EXPECT_EQ(EffectName(effect), spec[i]);
        EXPECT_EQ(EffectFromName(spec[i]), effect) << spec[i];
    }
    EXPECT_EQ(EffectFromName("empirical"), std::nullopt);
    EXPECT_EQ(ChannelName(Channel::kScans), "scans");
    EXPECT_EQ(ChannelName(Channel::kGantry), "gantry");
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

}  // namespace
}  // namespace sistr::diagnose
