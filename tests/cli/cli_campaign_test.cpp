// `sistr run CAMPAIGN` and `--shard K/N`: every run recorded in its own folder, an index beside.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_support.hpp"
#include "sistr/recording/scans_csv.hpp"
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

// The sheet (SheetExperimentYaml, held 0.8 s) swept over the air: clear, the paper's smoke of
// 15 m visibility, and a blinding 2 m; two seeds each.
constexpr const char* kSheetSmoke = R"(campaign: sheet-smoke
experiment: sheet.yaml
sweep:
  key: obscurant
  values:
    - {type: none}
    - {type: uniform, visibility_m: 15}
    - {type: uniform, visibility_m: 2}
seeds: [1, 2]
)";

// Mean of the returns of beams 178-182 (within 1 deg of the middle beam), from scans.csv.
double MiddleBeamsMeanM(const std::filesystem::path& recording) {
    const recording::ScanTable scans = recording::ReadScansCsv(recording / "scans.csv", 361);
    double sum = 0.0;
    int n = 0;
    for (std::size_t s = 0; s < scans.Scans(); ++s) {
        for (int beam = 178; beam <= 182; ++beam) {
            const int mm = scans.Row(s)[static_cast<std::size_t>(beam)];
            if (mm == 0) continue;
            sum += mm / 1000.0;
            ++n;
        }
    }
    return sum / n;
}

TEST(CliCampaign,
     TheCampaignsPageGivesTheSweptValueAgainstTheMiddleBeamsStatisticsAndTheSeedsSpread) {
    const TempDir dir("campaign-report");
    dir.Write("sheet.yaml", SheetExperimentYaml(0.8));
    const auto file = dir.Write("sheet_smoke.yaml", kSheetSmoke);
    const auto out = dir / "out";
    const CommandResult run = RunSistr({"run", file.string(), "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    EXPECT_NE(run.out.find("campaign report: " + (out / "report/campaign.html").string()),
              std::string::npos)
        << run.out;
    std::ifstream in(out / "report/campaign_statistics.json");
    const auto stats = nlohmann::json::parse(in);
    EXPECT_EQ(stats["beams"], nlohmann::json::parse("[178, 182]"));
    const auto& points = stats["points"];
    ASSERT_EQ(points.size(), 3u);
    const std::vector<std::string> swept = {"obscurant={type: none}",
                                            "obscurant={type: uniform, visibility_m: 15}",
                                            "obscurant={type: uniform, visibility_m: 2}"};
    for (std::size_t v = 0; v < 3; ++v) {
        const auto& p = points[v];
        EXPECT_EQ(p["swept"], swept[v]);
        // Runs 2v+1 and 2v+2 are this value's two seeds: their means, and the sample sd across
        // the two, |a - b| / sqrt(2).
        char a_name[32], b_name[32];
        std::snprintf(a_name, sizeof(a_name), "sheet-smoke-%03zu", 2 * v + 1);
        std::snprintf(b_name, sizeof(b_name), "sheet-smoke-%03zu", 2 * v + 2);
        EXPECT_EQ(p["runs"], nlohmann::json::array({a_name, b_name}));
        const double a = MiddleBeamsMeanM(out / a_name), b = MiddleBeamsMeanM(out / b_name);
        EXPECT_NEAR(p["mean_range_m"]["mean"].get<double>(), (a + b) / 2.0, 1e-12) << swept[v];
        EXPECT_NEAR(p["mean_range_m"]["sd"].get<double>(), std::abs(a - b) / std::sqrt(2.0), 1e-12)
            << swept[v];
        EXPECT_EQ(p["mean_range_m"]["runs"], 2);
    }
    // The seed paper's Fig. 6: clear air 300.05 cm, sd 1.11 cm; smoke of 15 m visibility
    // 96.5 cm, sd 3.63 cm (100 readings a run: the mean within a few of its standard errors).
    EXPECT_NEAR(points[0]["mean_range_m"]["mean"].get<double>(), 3.0005, 0.005);
    EXPECT_NEAR(points[0]["range_sd_m"]["mean"].get<double>(), 0.0111, 0.004);
    EXPECT_NEAR(points[1]["mean_range_m"]["mean"].get<double>(), 0.965, 0.02);
    EXPECT_NEAR(points[1]["range_sd_m"]["mean"].get<double>(), 0.0363, 0.015);
    // Denser smoke backscatters nearer still.
    EXPECT_LT(points[2]["mean_range_m"]["mean"].get<double>(),
              points[1]["mean_range_m"]["mean"].get<double>());
    for (const auto& p : points) EXPECT_EQ(p["no_return_fraction"]["mean"], 0.0);

    const std::string html = ReadText(out / "report/campaign.html");
    EXPECT_NE(html.find("<tr><th>obscurant={type: uniform, visibility_m: 15}</th><td "
                        "class=\"n\">2</td>"),
              std::string::npos);
    EXPECT_NE(html.find("From obscurant={type: uniform, visibility_m: 15} on the middle beams no "
                        "longer read"),
              std::string::npos);
    EXPECT_NE(html.find("<img src=\"data:image/png;base64,"), std::string::npos);
    EXPECT_EQ(PngSize(out / "report/campaign_statistics.png"), std::make_pair(1000, 1100));

    // Again from the directory, for the middle beam alone.
    const CommandResult again = RunSistr(
        {"campaign-report", out.string(), "--out", (dir / "middle").string(), "--beams", "180"});
    ASSERT_EQ(again.status, 0) << again.out << again.err;
    std::ifstream middle(dir / "middle/campaign_statistics.json");
    EXPECT_EQ(nlohmann::json::parse(middle)["beams"], nlohmann::json::parse("[180, 180]"));
}

TEST(CliCampaign, ACampaignReportOfADirectoryWithoutAnIndexNamesTheFile) {
    const TempDir dir("campaign-report-none");
    const CommandResult report = RunSistr({"campaign-report", dir.Path().string()});
    EXPECT_EQ(report.status, 1);
    EXPECT_NE(report.err.find((dir / "campaign.json").string() + ": cannot read"),
              std::string::npos)
        << report.err;
}

}  // namespace
}  // namespace sistr::testing
