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

// run.events is a table of time, kind and text (an obscurant change, which has no text, is
// described by its keys), each cell escaped; the conditions table no longer shows it as JSON.
TEST(CliReport, TheRunsEventsAreATableOfTimeKindAndText) {
    const TempDir dir("report-events");
    const auto rec = dir / "rec";
    std::filesystem::create_directories(rec);
    for (const char* file : {"gantry.csv", "scans.csv", "scene.json"}) {
        std::filesystem::copy_file(StoredLog("clear") / file, rec / file);
    }
    std::ifstream original(StoredLog("clear") / "recording.json");
    nlohmann::ordered_json meta = nlohmann::ordered_json::parse(original);
    meta["run"]["events"] = nlohmann::ordered_json::parse(R"([
        {"t": 0.25, "kind": "clip", "text": "z 6.2 m > limit 6.1 m & clipped"},
        {"t": 1.5, "kind": "obscurant", "type": "uniform", "visibility_m": 15.0}])");
    std::ofstream(rec / "recording.json") << meta.dump(2);
    const auto out = dir / "r";
    const CommandResult report = RunSistr({"report", rec.string(), "--out", out.string()});
    ASSERT_EQ(report.status, 0) << report.out << report.err;
    const std::string html = ReadText(out / "report.html");
    EXPECT_NE(html.find("<h3>Events</h3>\n<table class=\"events\"><thead><tr><th>time (s)</th>"
                        "<th>kind</th><th>text</th></tr></thead><tbody>\n"
                        "<tr><td class=\"n\">0.250</td><td>clip</td>"
                        "<td>z 6.2 m &gt; limit 6.1 m &amp; clipped</td></tr>\n"
                        "<tr><td class=\"n\">1.500</td><td>obscurant</td>"
                        "<td>type: uniform, visibility_m: 15.0</td></tr>\n</tbody></table>"),
              std::string::npos)
        << html.substr(0, 4000);
    EXPECT_EQ(html.find("run.events"), std::string::npos);
    EXPECT_EQ(html.find("&quot;kind&quot;"), std::string::npos);  // no raw JSON left
    EXPECT_NE(html.find("<th>run.status</th><td>completed</td>"), std::string::npos);
}

}  // namespace
}  // namespace sistr::testing
