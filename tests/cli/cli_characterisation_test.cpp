// The seed paper's characterisation (section 3.3, Fig. 6) end to end: `sistr run` on the
// built-in emulators (drives over Modbus TCP, the LMS200 over its telegram protocol), then
// `sistr report` on the middle beam's 500 samples, against the paper's published statistics.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

struct Statistics {
    double mean_cm = 0.0;
    double sd_cm = 0.0;
    int returns = 0;
};

// Runs the example with another seed (the targets hold "over a run of 500 samples with any
// seed") and reports its middle beam.
Statistics RunCharacterisation(const std::string& example, int seed) {
    const TempDir dir("characterisation");
    std::ifstream in(ExamplePath(example));
    std::string yaml((std::istreambuf_iterator<char>(in)), {});
    yaml = std::regex_replace(yaml, std::regex("seed: \\d+"), "seed: " + std::to_string(seed));
    yaml = std::regex_replace(yaml, std::regex("scene: \\.\\./scenes/"),
                              "scene: " + std::string(SISTR_SOURCE_DIR) + "/experiments/scenes/");
    const auto file = dir.Write(example, yaml);
    const auto rec = dir / "rec";
    const CommandResult run = RunSistr({"run", file.string(), "--out", rec.string()});
    EXPECT_EQ(run.status, 0) << run.out << run.err;
    EXPECT_EQ(RecordingError(rec, /*need_scans=*/true), "");
    const CommandResult report =
        RunSistr({"report", rec.string(), "--out", (dir / "report").string(), "--beams", "180"});
    EXPECT_EQ(report.status, 0) << report.out << report.err;
    std::ifstream stats_file(dir / "report/range_statistics.json");
    const auto stats = nlohmann::json::parse(stats_file)["runs"][0];
    return {stats["mean_m"].get<double>() * 100.0, stats["sd_m"].get<double>() * 100.0,
            stats["returns"].get<int>()};
}

TEST(Characterisation, ClearAirReadsTheSheetAt300Point05CentimetresWithTheSeedPapersSpread) {
    for (const int seed : {1, 29}) {
        const Statistics s = RunCharacterisation("characterisation_clear.yaml", seed);
        EXPECT_EQ(s.returns, 500) << seed;
        EXPECT_NEAR(s.mean_cm, 300.05, 0.3) << seed;
        EXPECT_NEAR(s.sd_cm, 1.11, 1.11 * 0.15) << seed;
    }
}

TEST(Characterisation, SmokeOfFifteenMetresVisibilityBlindsTheSensorAt96Point5Centimetres) {
    for (const int seed : {2, 41}) {
        const Statistics s = RunCharacterisation("characterisation_smoke.yaml", seed);
        EXPECT_EQ(s.returns, 500) << seed;
        EXPECT_NEAR(s.mean_cm, 96.5, 5.0) << seed;
        EXPECT_NEAR(s.sd_cm, 3.63, 3.63 * 0.30) << seed;
    }
}

}  // namespace
}  // namespace sistr::testing
