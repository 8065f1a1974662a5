// A diagnosis written, read back and written again is the same file byte for byte (spec section
// 6's JSON, DiagnosisJson), and what is read is what was written: the effects' kinds, axes and
// whole-number beams, the NaNs the file holds as null, spec 6.1's correlates and empirical effect,
// the stages in the pipeline's order.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>
#include <variant>

#include "error_message.hpp"
#include "file_text.hpp"
#include "sample_diagnosis.hpp"
#include "sistr/diagnose/diagnosis.hpp"
#include "temp_dir.hpp"

namespace sistr::diagnose {
namespace {

TEST(DiagnosisJsonRoundTrip, WrittenReadAndWrittenAgainIsTheSameFileByteForByte) {
    const sistr::testing::TempDir dir("diagnosis_round_trip");
    const std::filesystem::path first = dir / "first.json", second = dir / "second.json";
    WriteDiagnosisJson(testing::SampleDiagnosis(), first);
    WriteDiagnosisJson(ReadDiagnosisJson(first), second);
    const std::string text = sistr::testing::FileText(first);
    EXPECT_EQ(text, DiagnosisJson(testing::SampleDiagnosis()));
    EXPECT_EQ(sistr::testing::FileText(second), text);
}

TEST(DiagnosisJsonRoundTrip, ReadsEveryMemberTheWriterWrote) {
    const sistr::testing::TempDir dir("diagnosis_read");
    WriteDiagnosisJson(testing::SampleDiagnosis(), dir / "d.json");
    const Diagnosis d = ReadDiagnosisJson(dir / "d.json");

    EXPECT_TRUE(d.mismatch);
    EXPECT_FALSE(d.baseline.has_scans);
    EXPECT_EQ(d.baseline.gantry.n, 3000U);
    EXPECT_DOUBLE_EQ(d.baseline.gantry.nll_per_sample, -4.1);
    ASSERT_EQ(d.regions.size(), 2U);
    EXPECT_EQ(d.regions[0].beam1, 240);
    EXPECT_EQ(d.regions[0].axis, std::nullopt);
    EXPECT_EQ(d.regions[1].channel, Channel::kGantry);
    EXPECT_EQ(d.regions[1].beam0, std::nullopt);
    EXPECT_EQ(d.regions[1].axis, "pitch");

    ASSERT_EQ(d.effects.size(), 6U);
    const auto& smoke = std::get<ObscurantParams>(d.effects[0].params);
    EXPECT_EQ(smoke.beam0, 122);
    EXPECT_EQ(smoke.beam1, 238);
    EXPECT_DOUBLE_EQ(smoke.visibility_m, 14.2);
    EXPECT_EQ(d.effects[0].region, 0);
    EXPECT_TRUE(d.effects[0].after.has_scans);
    EXPECT_EQ(std::get<RangeBiasParams>(d.effects[1].params).bias_m, 0.1 + 0.2);  // exactly
    EXPECT_EQ(d.effects[1].region, std::nullopt);
    EXPECT_EQ(AxisOf(d.effects[2].params), Axis::kPitch);
    EXPECT_DOUBLE_EQ(std::get<ServoLagParams>(d.effects[2].params).time_constant_s, 0.125);
    EXPECT_TRUE(std::isnan(d.effects[3].stderr_.at("pitch")));
    EXPECT_DOUBLE_EQ(d.effects[3].stderr_.at("yaw"), 3e-4);
    EXPECT_TRUE(std::isnan(d.effects[3].delta_bic));
    EXPECT_EQ(AxisOf(d.effects[4].params), Axis::kY);
    EXPECT_TRUE(d.effects[4].stderr_.empty());
    EXPECT_FALSE(d.effects[4].after.has_scans);
    EXPECT_EQ(d.effects[4].explanation, "y does not move below 31 mm/s.");
    const auto& term = std::get<EmpiricalParams>(d.effects[5].params);
    EXPECT_EQ(term.variable, ResidualVariable::kBeam);
    EXPECT_EQ(term.form, "Fourier series in beam, period 20.03, 1 harmonic");
    EXPECT_EQ(term.basis_size, 3);
    EXPECT_DOUBLE_EQ(term.explained_fraction, 0.8125);
    EXPECT_EQ(term.beam1, 15);
    EXPECT_EQ(d.effects[5].region, 0);

    ASSERT_EQ(d.unexplained.size(), 2U);
    EXPECT_EQ(d.unexplained[0].what, "a pattern across beams");
    ASSERT_EQ(d.unexplained[0].correlates.size(), 3U);
    EXPECT_EQ(d.unexplained[0].correlates[0], (Correlate{ResidualVariable::kBeam, 0.8125}));
    EXPECT_EQ(d.unexplained[0].correlates[2], (Correlate{ResidualVariable::kIncidenceDeg, 0.0}));
    EXPECT_TRUE(d.unexplained[1].correlates.empty());
    EXPECT_EQ(d.unexplained[1].region.axis, "yaw");

    ASSERT_EQ(d.timings.size(), 4U);
    EXPECT_EQ(d.timings[0].stage, "predict and compare");
    EXPECT_EQ(d.timings[3].stage, "unexplained and figures");
    EXPECT_DOUBLE_EQ(d.timings[2].seconds, 3.0);
}

// Spec 6.1's keys as its text writes them: the empirical effect's `variable` and `form` first, as
// text, and each correlate as {"variable", "explained_fraction"}.
TEST(DiagnosisJsonRoundTrip, TheEmpiricalEffectAndTheCorrelatesAreWrittenInSpec61sForm) {
    const nlohmann::ordered_json j =
        nlohmann::ordered_json::parse(DiagnosisJson(testing::SampleDiagnosis()));
    const auto& e = j["effects"][5];
    EXPECT_EQ(e["name"], "empirical");
    ASSERT_GE(e["params"].size(), 2U);
    EXPECT_EQ(e["params"].begin().key(), "variable");
    EXPECT_EQ(e["params"]["variable"], "beam");
    EXPECT_EQ(std::next(e["params"].begin()).key(), "form");
    EXPECT_TRUE(e["params"]["form"].is_string());
    EXPECT_EQ(e["params"]["basis_size"], 3);
    EXPECT_EQ(j["unexplained"][0]["correlates"][0].dump(),
              R"({"variable":"beam","explained_fraction":0.8125})");
    EXPECT_FALSE(j["unexplained"][0].contains("correlations"));
    EXPECT_EQ(j["unexplained"][1]["correlates"].dump(), "[]");
}

TEST(DiagnosisJsonRoundTrip, TheReportsMembersAreNotInTheFileAndStayEmpty) {
    const sistr::testing::TempDir dir("diagnosis_report_members");
    WriteDiagnosisJson(testing::SampleDiagnosis(), dir / "d.json");
    const Diagnosis d = ReadDiagnosisJson(dir / "d.json");
    EXPECT_TRUE(d.residual_before.values.empty());
    EXPECT_TRUE(d.scan_residuals_before.empty());
    EXPECT_TRUE(d.gantry_axes.empty());
    EXPECT_TRUE(d.gantry_t.empty());
    EXPECT_DOUBLE_EQ(d.fitted_range_sd_m, Diagnosis{}.fitted_range_sd_m);
}

TEST(DiagnosisJsonRoundTrip, AFileWithoutTimingsReadsAsNoStages) {
    const sistr::testing::TempDir dir("diagnosis_no_timings");
    Diagnosis quiet;
    quiet.timings.clear();
    std::string text = DiagnosisJson(quiet);
    const std::string timings = ",\n  \"timing_s\": {}";
    ASSERT_NE(text.find(timings), std::string::npos) << text;
    text.erase(text.find(timings), timings.size());
    const Diagnosis d = ReadDiagnosisJson(dir.Write("d.json", text));
    EXPECT_TRUE(d.timings.empty());
    EXPECT_FALSE(d.mismatch);
    EXPECT_EQ(DiagnosisJson(d), DiagnosisJson(quiet));
}

TEST(DiagnosisJsonRoundTrip, AFileThatCannotBeWrittenIsAnErrorNamingIt) {
    const sistr::testing::TempDir dir("diagnosis_unwritable");
    const std::filesystem::path file = dir / "no-such-directory" / "d.json";
    EXPECT_EQ(sistr::testing::ErrorMessageOf(
                  [&] { WriteDiagnosisJson(testing::SampleDiagnosis(), file); }),
              file.string() + ": cannot write");
}

}  // namespace
}  // namespace sistr::diagnose
