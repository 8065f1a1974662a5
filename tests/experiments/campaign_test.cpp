#include "sistr/experiments/campaign.hpp"

#include <gtest/gtest.h>

#include <set>

#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::experiments {
namespace {

const std::filesystem::path kExamples =
    std::filesystem::path(SISTR_SOURCE_DIR) / "experiments/examples";

TEST(Campaign, TheSmokeSweepExpandsIntoEveryVisibilityWithEverySeed) {
    const Campaign c = LoadCampaign(kExamples / "smoke_sweep.yaml");
    ASSERT_EQ(c.runs.size(), 10u * 3u);
    EXPECT_EQ(c.runs[0].experiment.obscurant.type, ObscurantType::kNone);
    EXPECT_EQ(c.runs[0].experiment.seed, 1u);
    EXPECT_EQ(c.runs[2].experiment.seed, 3u);
    EXPECT_EQ(c.runs[3].experiment.obscurant.type, ObscurantType::kUniform);
    EXPECT_DOUBLE_EQ(c.runs[3].experiment.obscurant.visibility_m, 200.0);
    EXPECT_DOUBLE_EQ(c.runs.back().experiment.obscurant.visibility_m, 2.0);
    EXPECT_EQ(c.runs.back().name, "smoke-sweep-030");
    EXPECT_EQ(c.runs.back().experiment.scan_count, 500);  // the base experiment's
    EXPECT_NE(c.runs[3].conditions.find("visibility_m: 200"), std::string::npos)
        << c.runs[3].conditions;
}

TEST(Campaign, ShardsAreDisjointAndTogetherCoverTheCampaign) {
    std::multiset<std::size_t> owned;
    for (int k = 1; k <= 4; ++k) {
        const Shard shard = Shard::Parse(std::to_string(k) + "/4");
        for (std::size_t run = 0; run < 30; ++run) {
            if (shard.Owns(run)) owned.insert(run);
        }
    }
    ASSERT_EQ(owned.size(), 30u);
    for (std::size_t run = 0; run < 30; ++run) EXPECT_EQ(owned.count(run), 1u) << run;
    EXPECT_THROW(Shard::Parse("3/2"), Error);
    EXPECT_THROW(Shard::Parse("0/2"), Error);
    EXPECT_THROW(Shard::Parse("1-2"), Error);
}

TEST(Campaign, ARangeSweepsANestedKey) {
    const sistr::testing::TempDir dir("campaign-range");
    dir.Write(
        "base.yaml",
        "name: b\nkind: rig_sweep\npath:\n  start: {xyz: [1, 1, 2]}\n  hold_s: 1\n  waypoints: []\n"
        "obscurant: {type: uniform, visibility_m: 10}\n");
    const Campaign c = LoadCampaign(
        dir.Write("c.yaml",
                  "campaign: r\nexperiment: base.yaml\n"
                  "sweep: {key: obscurant.visibility_m, range: {from: 5, to: 20, step: 5}}\n"
                  "repeat: 2\n"));
    ASSERT_EQ(c.runs.size(), 4u * 2u);
    EXPECT_DOUBLE_EQ(c.runs[0].experiment.obscurant.visibility_m, 5.0);
    EXPECT_DOUBLE_EQ(c.runs[7].experiment.obscurant.visibility_m, 20.0);
    EXPECT_NE(c.runs[1].conditions.find("repeat=2"), std::string::npos);
}

TEST(Campaign, AValueThatBreaksTheExperimentNamesTheRunAndTheKey) {
    const sistr::testing::TempDir dir("campaign-bad");
    dir.Write("base.yaml",
              "name: b\nkind: rig_sweep\npath:\n  start: {xyz: [1, 1, 2]}\n  hold_s: 1\n  "
              "waypoints: []\n");
    try {
        LoadCampaign(
            dir.Write("c.yaml",
                      "campaign: bad\nexperiment: base.yaml\n"
                      "sweep: {key: obscurant, values: [{type: uniform, visibility_m: -3}]}\n"));
        FAIL() << "expected an error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("run bad-001"), std::string::npos) << what;
        EXPECT_NE(what.find("obscurant.visibility_m"), std::string::npos) << what;
    }
}

TEST(Campaign, UnknownKeysAndMissingBasesAreErrorsWithTheirLine) {
    const sistr::testing::TempDir dir("campaign-keys");
    try {
        LoadCampaign(dir.Write("c.yaml", "campaign: x\nexperiment: nowhere.yaml\n"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("c.yaml:2: experiment: no such file"),
                  std::string::npos)
            << e.what();
    }
    dir.Write("base.yaml",
              "name: b\nkind: rig_sweep\npath:\n  start: {xyz: [1, 1, 2]}\n  hold_s: 1\n  "
              "waypoints: []\n");
    try {
        LoadCampaign(dir.Write("d.yaml", "campaign: x\nexperiment: base.yaml\nsweeps: []\n"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("d.yaml:3: sweeps: unknown key"), std::string::npos)
            << e.what();
    }
}

// Sweeps multiply: five axes of ten values is 100,000 runs from five short lines. Refused before
// any run is loaded (found as a slow input by fuzz_experiment_yaml), naming the campaign.
TEST(Campaign, MoreThanTenThousandRunsIsRefusedBeforeAnyIsLoaded) {
    const sistr::testing::TempDir dir("campaign-huge");
    dir.Write("base.yaml",
              "name: b\nkind: rig_sweep\nseed: 1\nnotes: n\nscans: 1\nclip: false\n"
              "path:\n  start: {xyz: [1, 1, 2]}\n  hold_s: 1\n  waypoints: []\n");
    std::string sweep = "sweep:\n";
    for (const char* key : {"seed", "notes", "scans", "clip", "path.hold_s"}) {
        sweep += std::string("  - {key: ") + key + ", values: [0, 1, 2, 3, 4, 5, 6, 7, 8, 9]}\n";
    }
    for (const std::string& extra : {sweep, std::string("repeat: 10000\nseeds: [1, 2]\n")}) {
        try {
            LoadCampaign(dir.Write("c.yaml", "campaign: huge\nexperiment: base.yaml\n" + extra));
            FAIL() << extra;
        } catch (const Error& e) {
            EXPECT_NE(
                std::string(e.what()).find(
                    "c.yaml:1: campaign: its sweep, seeds and repeat make more than 10000 runs"),
                std::string::npos)
                << e.what();
        }
    }
    const Campaign fits = LoadCampaign(
        dir.Write("c.yaml", "campaign: ok\nexperiment: base.yaml\nrepeat: 5000\nseeds: [1, 2]\n"));
    EXPECT_EQ(fits.runs.size(), 10000u);
}

}  // namespace
}  // namespace sistr::experiments
