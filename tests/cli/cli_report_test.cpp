// `sistr report`: the Fig. 6 statistics and histogram of the project's stored characterisation
// and (a conformance test) of one made outside the project.
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

// A sheet 3 m ahead of the middle beam in clear air: the beams within 1 deg of the middle read
// 300 cm with the seed paper's spread, sd 1.11 cm, within what `scans` scans resolve.
void ExpectThreeMetresWithTheClearAirSpread(const std::filesystem::path& recording, int scans,
                                            double sd_tolerance) {
    const TempDir dir("report");
    const CommandResult report =
        RunSistr({"report", recording.string(), "--out", dir.Path().string()});
    ASSERT_EQ(report.status, 0) << report.out << report.err;
    std::ifstream in(dir / "range_statistics.json");
    const auto stats = nlohmann::json::parse(in)["runs"][0];
    EXPECT_EQ(stats["beams"][0], 178);
    EXPECT_EQ(stats["beams"][1], 182);
    EXPECT_EQ(stats["samples"], scans * 5);
    EXPECT_NEAR(stats["mean_m"].get<double>(), 3.0, 0.003);
    EXPECT_NEAR(stats["sd_m"].get<double>(), 0.0111, 0.0111 * sd_tolerance);
    EXPECT_EQ(PngSize(dir / "range_histogram.png"), std::make_pair(1000, 620));
}

TEST(CliReport, TheStoredCharacterisationReadsThreeMetresWithTheClearAirSpread) {
    ExpectThreeMetresWithTheClearAirSpread(StoredLog("clear"), 40, 0.2);
}

// Conformance; the independent README says the same: 300 cm, sd about 1.1 cm.
TEST(CliReport, TheIndependentCharacterisationReadsThreeMetresWithTheClearAirSpread) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-characterisation-3m");
    ExpectThreeMetresWithTheClearAirSpread(IndependentExample("null-characterisation-3m"), 500,
                                           0.15);
}

TEST(CliReport, ABeamTheSensorDoesNotHaveIsNamed) {
    const TempDir dir("report-beams");
    const CommandResult report = RunSistr({"report", StoredLog("clear").string(), "--out",
                                           dir.Path().string(), "--beams", "300-400"});
    EXPECT_EQ(report.status, 1);
    EXPECT_NE(report.err.find("beam 400 does not exist"), std::string::npos) << report.err;
}

TEST(CliReport, AGantryOnlyRecordingStillGetsItsTrackingAndConditions) {
    const TempDir dir("report-gantry");
    const auto rec = dir / "rec";
    // A gantry-only recording (the spec allows scans.csv to be absent).
    std::filesystem::create_directories(rec);
    for (const char* file : {"recording.json", "gantry.csv", "scene.json"}) {
        std::filesystem::copy_file(StoredLog("sweep") / file, rec / file);
    }
    const auto out = dir / "r";
    const CommandResult report = RunSistr({"report", rec.string(), "--out", out.string()});
    ASSERT_EQ(report.status, 0) << report.out << report.err;
    EXPECT_EQ(PngSize(out / "tracking_regress-sweep.png"), std::make_pair(1200, 1100));
    EXPECT_TRUE(std::filesystem::exists(out / "tracking_regress-sweep.csv"));
    EXPECT_FALSE(std::filesystem::exists(out / "range_time_regress-sweep.png"));
    EXPECT_FALSE(std::filesystem::exists(out / "range_histogram.png"));
    std::ifstream in(out / "report.html");
    const std::string html((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(html.find("no scans.csv (a gantry-only run)"), std::string::npos);
    std::ifstream stats(out / "range_statistics.json");
    EXPECT_TRUE(nlohmann::json::parse(stats)["runs"].empty());
}

TEST(CliReport, ARecordingWithNeitherGantryNorScansHasNothingToReport) {
    const TempDir dir("report-empty");
    const auto rec = dir / "rec";
    std::filesystem::create_directories(rec);
    std::filesystem::copy_file(StoredLog("sweep") / "recording.json", rec / "recording.json");
    const CommandResult report = RunSistr({"report", rec.string(), "--out", (dir / "r").string()});
    EXPECT_EQ(report.status, 1);
    EXPECT_NE(report.err.find("nothing to report"), std::string::npos) << report.err;
}

}  // namespace
}  // namespace sistr::testing
