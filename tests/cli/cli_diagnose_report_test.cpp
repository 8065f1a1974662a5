// `sistr diagnose --report DIR`: the figures and the self-contained page, from a Diagnosis built
// by hand (so every value drawn is known) and through the real binary on a recording written
// outside the project.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <random>

#include "cli_support.hpp"
#include "sistr/core/error.hpp"
#include "sistr/reports/diagnosis_report.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using diagnose::Diagnosis;
namespace fs = std::filesystem;

// The base64 payloads of the page's data: URIs, in order.
std::vector<std::string> EmbeddedPngs(const std::string& html) {
    const std::string prefix = "src=\"data:image/png;base64,";
    std::vector<std::string> out;
    for (std::size_t at = html.find(prefix); at != std::string::npos;
         at = html.find(prefix, at + 1)) {
        const std::size_t begin = at + prefix.size();
        out.push_back(html.substr(begin, html.find('"', begin) - begin));
    }
    return out;
}

// Residuals in sigma: three column blocks (+8, +5, -8 sigma) over 20 time bins, the first five
// empty; after the effects, zero with the same empty bins.
diagnose::ResidualImage Image(bool before) {
    diagnose::ResidualImage img;
    img.rows = 20, img.cols = 30, img.t0 = 0.0, img.t1 = 10.0;
    for (int r = 0; r < img.rows; ++r) {
        for (int c = 0; c < img.cols; ++c) {
            const float v = !before ? 0.0f : c < 10 ? 8.0f : c < 20 ? 5.0f : -8.0f;
            img.values.push_back(r < 5 ? NAN : v);
        }
    }
    return img;
}

Diagnosis HandMadeDiagnosis() {
    Diagnosis d;
    d.mismatch = true;
    d.baseline.has_scans = true;
    d.baseline.scans = {6000, 0.0342, 3.91};
    d.baseline.gantry = {6006, 0.00211, 1.27};
    d.regions.push_back({diagnose::Channel::kGantry, 1.0, 9.0, std::nullopt, std::nullopt, "x",
                         "the x encoder trails its command"});
    diagnose::DiagnosedEffect lag;
    lag.params = diagnose::ServoLagParams{Axis::kX, 0.123};
    lag.stderr_["time_constant_s"] = 0.004;
    lag.region = 0;
    lag.delta_bic = -512.3;
    lag.after = d.baseline;
    lag.after.gantry = {6006, 0.00102, -0.52};
    lag.explanation = "The x axis follows its command 123 ms late (a first-order servo).";
    d.effects.push_back(lag);
    diagnose::DiagnosedEffect limit = lag;
    limit.params = diagnose::VelocityLimitParams{Axis::kYaw, 0.97};
    limit.stderr_ = {{"v_max", NAN}};  // found by search
    limit.region.reset();
    limit.explanation = "The yaw axis turns no faster than 0.97 rad/s.";
    d.effects.push_back(limit);
    d.unexplained.push_back(
        {{diagnose::Channel::kScans, 2.0, 4.0, 20, 29, std::nullopt, "short readings"},
         {{diagnose::ResidualVariable::kRangeM, 0.81}, {diagnose::ResidualVariable::kTimeS, 0.12}},
         "short readings"});
    d.timings = {{"predict", 0.25}, {"explain", 1.5}};
    d.residual_before = Image(true);
    d.residual_after = Image(false);
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 0.0111f);
    for (int i = 0; i < 3000; ++i)
        d.scan_residuals_before.push_back(noise(rng) + (i % 10 == 0 ? -0.08f : 0.0f));
    for (int i = 0; i < 3000; ++i) d.scan_residuals_after.push_back(noise(rng));
    d.fitted_range_sd_m = 0.0111;
    d.gantry_axes = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (int i = 0; i <= 1000; ++i) d.gantry_t.push_back(0.01 * i);
    d.gantry_residual_before.assign(6, std::vector<float>(d.gantry_t.size(), 0.0f));
    d.gantry_residual_after = d.gantry_residual_before;
    for (std::size_t i = 0; i < d.gantry_t.size(); ++i) {
        d.gantry_residual_before[0][i] = 0.002f * static_cast<float>(std::sin(d.gantry_t[i]));
        d.gantry_residual_after[0][i] = 0.0002f * static_cast<float>(std::sin(7.0 * d.gantry_t[i]));
        d.gantry_residual_before[5][i] = d.gantry_residual_after[5][i] = 0.0005f;
    }
    return d;
}

// The pixel at fractions (fx, fy) of the residual image's plot box, which spans 0.09-0.80 of
// the width and 0.1-0.9 of the height, y up.
cv::Vec3b ImagePixel(const cv::Mat& bgr, double fx, double fy) {
    const int x = static_cast<int>((0.09 + 0.71 * fx) * bgr.cols);
    const int y = static_cast<int>((1.0 - (0.1 + 0.8 * fy)) * bgr.rows);
    return bgr.at<cv::Vec3b>(y, x);
}

TEST(CliDiagnoseReport, WritesEveryFigureAndThePageEmbedsThemAndNamesTheEffect) {
    const TempDir dir("diagnose-report-hand");
    const fs::path out = dir / "report";
    const fs::path page = reports::WriteDiagnosisReport(HandMadeDiagnosis(), "hand <made>", out);
    EXPECT_EQ(page, out / "diagnosis.html");
    EXPECT_EQ(PngSize(out / "residuals_before.png"), std::make_pair(1000, 700));
    EXPECT_EQ(PngSize(out / "residuals_after.png"), std::make_pair(1000, 700));
    EXPECT_EQ(PngSize(out / "residual_histogram.png"), std::make_pair(1000, 620));
    // Two axes have residuals (x and yaw): two panels of 230 px and a 60 px margin.
    EXPECT_EQ(PngSize(out / "gantry_residuals.png"), std::make_pair(1200, 2 * 230 + 60));
    const auto json = nlohmann::json::parse(ReadText(out / "diagnosis.json"));
    EXPECT_EQ(json["effects"][0]["name"], "servo_lag");

    const std::string html = ReadText(page);
    // Each figure embedded whole: a PNG's base64 starts with its signature's, and its length is
    // the file's in base64.
    const std::vector<std::string> embedded = EmbeddedPngs(html);
    const std::vector<std::string> files = {"residuals_before.png", "residuals_after.png",
                                            "residual_histogram.png", "gantry_residuals.png"};
    ASSERT_EQ(embedded.size(), files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        EXPECT_EQ(embedded[i].rfind("iVBORw0KGgo", 0), 0u) << files[i];
        EXPECT_EQ(embedded[i].size(), 4 * ((fs::file_size(out / files[i]) + 2) / 3)) << files[i];
        EXPECT_NE(html.find("href=\"" + files[i] + "\""), std::string::npos) << files[i];
    }
    EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "the page must be self-contained";
    EXPECT_NE(html.find("hand &lt;made&gt;"), std::string::npos);
    EXPECT_NE(html.find("Mismatch: yes"), std::string::npos);
    EXPECT_NE(html.find("<td>servo_lag</td>"), std::string::npos);
    EXPECT_NE(html.find("axis = x; time_constant_s = 0.123 \xC2\xB1 0.004"), std::string::npos);
    EXPECT_NE(html.find("<td>velocity_limit</td><td>axis = yaw; v_max = 0.97 (no standard error)"),
              std::string::npos);
    EXPECT_NE(html.find("-512.3"), std::string::npos);
    EXPECT_NE(html.find("123 ms late (a first-order servo)"), std::string::npos);
    EXPECT_NE(html.find("range_m 0.81, time_s 0.12"),
              std::string::npos);  // the unexplained's correlates
    EXPECT_NE(html.find("the x encoder trails its command"), std::string::npos);  // the region
    EXPECT_NE(
        html.find("<td class=\"n\">6000</td><td class=\"n\">0.0342</td><td class=\"n\">3.910</td>"),
        std::string::npos);  // the baseline's scans row
    EXPECT_NE(html.find("<td>explain</td><td class=\"n\">1.50</td>"), std::string::npos);
    EXPECT_NE(html.find("axes x, yaw;"), std::string::npos);
}

TEST(CliDiagnoseReport, TheResidualImageIsClampedOnADivergingMapWithEmptyCellsGrey) {
    const TempDir dir("diagnose-report-image");
    reports::WriteDiagnosisReport(HandMadeDiagnosis(), "image", dir.Path());
    const cv::Mat before = cv::imread((dir / "residuals_before.png").string(), cv::IMREAD_COLOR);
    const cv::Mat after = cv::imread((dir / "residuals_after.png").string(), cv::IMREAD_COLOR);
    ASSERT_FALSE(before.empty());
    ASSERT_FALSE(after.empty());
    // OpenCV's order is blue, green, red.
    const cv::Vec3b over = ImagePixel(before, 5.0 / 30, 0.75),
                    at_clamp = ImagePixel(before, 15.0 / 30, 0.75);
    const cv::Vec3b under = ImagePixel(before, 25.0 / 30, 0.75),
                    empty = ImagePixel(before, 0.5, 0.1);
    EXPECT_GT(over[2], over[0] + 80) << "+8 sigma is red";
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(over[c], at_clamp[c], 3) << "+8 sigma is drawn as +5";
    EXPECT_GT(under[0], under[2] + 80) << "-8 sigma is blue";
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(empty[c], 150, 3) << "an empty cell is grey";
    const cv::Vec3b zero = ImagePixel(after, 0.5, 0.75);
    for (int c = 0; c < 3; ++c) EXPECT_GT(zero[c], 235) << "a zero residual is white";
}

TEST(CliDiagnoseReport, WithoutScansOnlyTheGantryAxesWithAResidualAreDrawn) {
    const TempDir dir("diagnose-report-gantry");
    Diagnosis d = HandMadeDiagnosis();
    d.baseline.has_scans = false;
    d.residual_before = d.residual_after = {};
    d.scan_residuals_before.clear();
    d.scan_residuals_after.clear();
    d.gantry_residual_before[0].assign(d.gantry_t.size(), 0.0f);
    d.gantry_residual_after[0].assign(d.gantry_t.size(), 0.0f);
    reports::WriteDiagnosisReport(d, "gantry only", dir.Path());
    EXPECT_FALSE(fs::exists(dir / "residuals_before.png"));
    EXPECT_FALSE(fs::exists(dir / "residual_histogram.png"));
    EXPECT_EQ(PngSize(dir / "gantry_residuals.png"), std::make_pair(1200, 230 + 60));  // yaw alone
    const std::string html = ReadText(dir / "diagnosis.html");
    EXPECT_EQ(EmbeddedPngs(html).size(), 1u);
    EXPECT_NE(html.find("no residual images"), std::string::npos);
    EXPECT_NE(html.find("axes yaw;"), std::string::npos);
}

TEST(CliDiagnoseReport, AResidualImageOfTheWrongSizeIsAnErrorNamingTheFigure) {
    const TempDir dir("diagnose-report-bad");
    Diagnosis d = HandMadeDiagnosis();
    d.residual_after.values.pop_back();
    try {
        reports::WriteDiagnosisReport(d, "bad", dir.Path());
        FAIL() << "a residual image of 599 values for 20 x 30 cells was drawn";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(
                      "residuals_after.png: the residual image has 599 values for 20 x 30"),
                  std::string::npos)
            << e.what();
    }
}

// `sistr diagnose --report` on a recording that follows the nominal model: the page, its four
// embedded figures and the JSON beside it.
void ExpectTheReportOfANullRecording(const fs::path& recording) {
    const TempDir dir("diagnose-report-cli");
    const fs::path report = dir / "report";
    const CommandResult run = RunSistr({"diagnose", recording.string(), "--json",
                                        (dir / "d.json").string(), "--report", report.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    EXPECT_NE(run.out.find("report: " + (report / "diagnosis.html").string()), std::string::npos)
        << run.out;
    EXPECT_EQ(ReadText(report / "diagnosis.json"), ReadText(dir / "d.json"));
    const std::string html = ReadText(report / "diagnosis.html");
    EXPECT_NE(html.find("Mismatch: no"), std::string::npos);
    for (const char* png :
         {"residuals_before.png", "residuals_after.png", "residual_histogram.png"}) {
        EXPECT_EQ(PngSize(report / png).first, 1000) << png;
        EXPECT_NE(html.find(std::string("href=\"") + png + "\""), std::string::npos) << png;
    }
    EXPECT_EQ(PngSize(report / "gantry_residuals.png").first, 1200);
    EXPECT_EQ(EmbeddedPngs(html).size(), 4u);
}

TEST(CliDiagnoseReport, TheRealBinaryWritesTheReportOfTheClearAirCharacterisation) {
    const TempDir dir("diagnose-report-clear");
    ASSERT_EQ(RecordClearCharacterisation(dir / "rec").status, 0);
    ExpectTheReportOfANullRecording(dir / "rec");
}

// Conformance: a recording an independent implementation of the spec wrote.
TEST(CliDiagnoseReport, TheRealBinaryWritesTheReportOfAnOutsideRecording) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-characterisation-3m");
    ExpectTheReportOfANullRecording(IndependentExample("null-characterisation-3m"));
}

}  // namespace
}  // namespace sistr::testing
