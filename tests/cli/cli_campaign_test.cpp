// `sistr run CAMPAIGN` and `--shard K/N`: every run recorded in its own folder, an index beside.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

constexpr const char* kBase = R"(name: base
kind: rig_sweep
scans: 20
sensor: {mount: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}}
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  hold_s: 0.8
  waypoints: []
)";

constexpr const char* kCampaign = R"(campaign: units
experiment: base.yaml
sweep: {key: sensor.units, values: [mm, cm]}
seeds: [4, 5]
)";

nlohmann::json Index(const std::filesystem::path& out) {
    std::ifstream in(out / "campaign.json");
    return nlohmann::json::parse(in);
}

TEST(CliCampaign, EveryRunIsRecordedInItsOwnFolderWithAnIndex) {
    const TempDir dir("campaign");
    dir.Write("base.yaml", kBase);
    const auto file = dir.Write("units.yaml", kCampaign);
    const auto out = dir / "out";
    const CommandResult run = RunSistr({"run", file.string(), "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    const auto index = Index(out);
    ASSERT_EQ(index["runs"].size(), 4u);
    for (const auto& r : index["runs"]) {
        const auto rec = out / r["recording"].get<std::string>();
        EXPECT_EQ(RecordingError(rec, /*need_scans=*/true), "") << rec;
        EXPECT_EQ(r["exit_status"], 0);
    }
    // The sweep reached the sensor: the third run records centimetres.
    std::ifstream meta(out / "units-003/recording.json");
    EXPECT_EQ(nlohmann::json::parse(meta)["sensor"]["units"], "cm");
}

TEST(CliCampaign, TwoShardsRunDisjointHalves) {
    const TempDir dir("campaign-shard");
    dir.Write("base.yaml", kBase);
    const auto file = dir.Write("units.yaml", kCampaign);
    // Each shard records into its own store, as on two machines of a batch system.
    ASSERT_EQ(RunSistr({"run", file.string(), "--out", (dir / "a").string(), "--shard", "1/2",
                        "--store", (dir / "a.sqlite").string()})
                  .status,
              0);
    ASSERT_EQ(RunSistr({"run", file.string(), "--out", (dir / "b").string(), "--shard", "2/2",
                        "--store", (dir / "b.sqlite").string()})
                  .status,
              0);
    std::set<std::string> a, b;
    const auto index_a = Index(dir / "a"), index_b = Index(dir / "b");
    for (const auto& r : index_a["runs"]) a.insert(r["name"].get<std::string>());
    for (const auto& r : index_b["runs"]) b.insert(r["name"].get<std::string>());
    EXPECT_EQ(a, (std::set<std::string>{"units-001", "units-003"}));
    EXPECT_EQ(b, (std::set<std::string>{"units-002", "units-004"}));
    const CommandResult bad =
        RunSistr({"run", file.string(), "--out", (dir / "c").string(), "--shard", "3/2"});
    EXPECT_EQ(bad.status, 1);
    EXPECT_NE(bad.err.find("--shard"), std::string::npos) << bad.err;

    // sistr merge joins the shards' stores; merging a shard again adds nothing.
    const std::string all = (dir / "all.sqlite").string();
    const CommandResult merged = RunSistr(
        {"merge", (dir / "a.sqlite").string(), (dir / "b.sqlite").string(), "--store", all});
    ASSERT_EQ(merged.status, 0) << merged.err;
    EXPECT_NE(merged.out.find("'units-004' merged as 4"), std::string::npos) << merged.out;
    const CommandResult again = RunSistr({"merge", (dir / "b.sqlite").string(), "--store", all});
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_NE(again.out.find("'units-002' already present as 3"), std::string::npos) << again.out;
    const CommandResult runs = RunSistr({"runs", "--store", all});
    for (const char* name : {"units-001", "units-002", "units-003", "units-004"}) {
        EXPECT_NE(runs.out.find(name), std::string::npos) << runs.out;
    }
    const CommandResult report =
        RunSistr({"report", "units-003", "--store", all, "--out", (dir / "report").string()});
    EXPECT_EQ(report.status, 0) << report.err;
}

}  // namespace
}  // namespace sistr::testing
