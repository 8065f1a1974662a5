// `sistr map` and `sistr map-eval` on real files: the seed paper's Fig. 2 (a gantry pass over the
// mock urban scene, Gaussian noise added to the encoder positions), the four public LMS logs with
// odometry against their measured relation errors and the published scan-matching figures, and
// bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

#include "cli_support.hpp"
#include "sistr/core/error.hpp"
#include "sistr/mapping/map_result.hpp"
#include "sistr/mapping/mapping_evaluation.hpp"
#include "sistr/mapping/mapping_run.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using nlohmann::json;

// As the report formats its figures (reports' FormatFixed).
std::string Fixed(double value, int digits) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", digits, value);
    return text;
}

json ReadJson(const std::filesystem::path& file) {
    std::ifstream in(file);
    return json::parse(in);
}

// The Fig. 2 pass, recorded once for the suite.
const std::filesystem::path& SweepRecording() {
    static TempDir dir("cli-map-sweep");
    static const bool made = [] {
        const auto run = RunSistr({"run", ExamplePath("rig_sweep.yaml").string(), "--out",
                                   (dir / "rec").string(), "--no-store"});
        EXPECT_EQ(run.status, 0) << run.err;
        return true;
    }();
    static const std::filesystem::path path = dir / "rec";
    (void)made;
    return path;
}

// The seed paper's Fig. 2 noise: independent Gaussian noise on the positions; its differences are
// noisier than the positions, so eq. 2 is given the larger sd (docs/mapping.md).
const std::vector<std::string> kFig2 = {"--add-pose-noise", "0.03", "--prior-sd-m", "0.03",
                                        "--diff-sd-m",      "0.05"};

TEST(CliMap, Fig2NoisyPassIsReconstructedWithSmallerPoseAndMapError) {
    TempDir out("cli-map-fig2");
    std::vector<std::string> args = {"map", SweepRecording().string(), "--out",
                                     (out / "map").string()};
    args.insert(args.end(), kFig2.begin(), kFig2.end());
    const auto result = RunSistr(args);
    ASSERT_EQ(result.status, 0) << result.err;
    const json map = ReadJson(out / "map" / "map.json");
    const json& pose = map["evaluation"]["pose_error_vs_encoders"];
    const json& cloud = map["evaluation"]["map_error_vs_scene"];
    // 3 cm per axis before; the scan term fixes the cross-track and vertical axes (along-track x is
    // not observable from one scan line to the next).
    EXPECT_GT(pose["before"]["rms_z_m"].get<double>(), 0.02);
    EXPECT_LT(pose["after"]["rms_z_m"].get<double>(), 0.01);
    EXPECT_LT(pose["after"]["rms_y_m"].get<double>(), 0.012);
    EXPECT_GT(cloud["before"]["p95_m"].get<double>(), 0.045);
    EXPECT_LT(cloud["after"]["p95_m"].get<double>(), 0.03);
    EXPECT_TRUE(map["converged"].get<bool>());

    std::ifstream poses(out / "map" / "poses.csv");
    std::string header;
    std::getline(poses, header);
    EXPECT_EQ(header, "t,x,y,z,roll,pitch,yaw");
    const auto rows = std::count(std::istreambuf_iterator<char>(poses), {}, '\n');
    EXPECT_EQ(static_cast<std::size_t>(rows), map["scans"].get<std::size_t>());
    std::ifstream ply(out / "map" / "map.ply", std::ios::binary);
    std::string line;
    std::getline(ply, line);
    EXPECT_EQ(line, "ply");
    std::getline(ply, line);
    EXPECT_EQ(line, "format binary_little_endian 1.0");
    EXPECT_EQ(PngSize(out / "map" / "elevation.png").first, map["elevation"]["cols"].get<int>());
    EXPECT_TRUE(std::filesystem::file_size(out / "map" / "elevation.tiff") >
                4u * map["elevation"]["cols"].get<std::size_t>() *
                    map["elevation"]["rows"].get<std::size_t>());

    // The report: map.json's before/after table, and the elevation before and after on one grid.
    const std::string page = ReadText(out / "map" / map["files"]["report"].get<std::string>());
    const auto row = [](const std::string& label, double before, double after) {
        return "<tr><th>" + label + "</th><td class=\"n\">" + Fixed(before, 4) +
               "</td><td class=\"n\">" + Fixed(after, 4) + "</td></tr>";
    };
    const std::string pose_row =
        row("pose error RMS, translation (m)", pose["before"]["rms_translation_m"].get<double>(),
            pose["after"]["rms_translation_m"].get<double>());
    const std::string p95_row =
        row("map error, 95th percentile (m)", cloud["before"]["p95_m"].get<double>(),
            cloud["after"]["p95_m"].get<double>());
    EXPECT_NE(page.find(pose_row), std::string::npos) << pose_row;
    EXPECT_NE(page.find(p95_row), std::string::npos) << p95_row;
    EXPECT_NE(page.find("<tr><th>" + std::to_string(map["iterations"].size()) + "</th>"),
              std::string::npos);
    std::size_t embedded = 0;
    for (std::size_t at = page.find("data:image/png;base64,"); at != std::string::npos;
         at = page.find("data:image/png;base64,", at + 1)) {
        ++embedded;
    }
    EXPECT_EQ(embedded, 2u);
    const auto before_png =
        PngSize(out / "map" / map["files"]["report_before_png"].get<std::string>());
    EXPECT_GT(before_png.first, 500);
    EXPECT_EQ(before_png,
              PngSize(out / "map" / map["files"]["report_after_png"].get<std::string>()));
}

TEST(CliMap, MapJsonReadsBackToTheSameBytes) {
    TempDir out("cli-map-read-back");
    const auto run = RunSistr({"map", SweepRecording().string(), "--out", (out / "map").string(),
                               "--max-iterations", "2"});
    ASSERT_EQ(run.status, 0) << run.err;
    const mapping::MapResult result = mapping::ReadMapJson(out / "map" / "map.json");
    EXPECT_EQ(result.alignment.config.dof, mapping::MappingDof::kSixDof);
    EXPECT_TRUE(result.evaluation.map_error_vs_scene.has_value());
    mapping::WriteMapJson(result, out / "again.json");
    EXPECT_EQ(ReadText(out / "again.json"), ReadText(out / "map" / "map.json"));
}

// RMS over 2 cm cells of the mat ridge (x 1.25-1.45, y 0.35-1.45, top 24 mm) of the cell's mean z
// minus the true 24 mm.
double RidgeHeightRms(const std::vector<Eigen::Vector3d>& points) {
    std::map<std::pair<int, int>, std::pair<double, int>> cells;
    for (const auto& p : points) {
        if (p.x() > 1.25 && p.x() < 1.45 && p.y() > 0.35 && p.y() < 1.45 && p.z() < 0.1) {
            auto& cell = cells[{static_cast<int>(p.x() / 0.02), static_cast<int>(p.y() / 0.02)}];
            cell.first += p.z();
            ++cell.second;
        }
    }
    double sq = 0.0;
    for (const auto& [key, cell] : cells) sq += std::pow(cell.first / cell.second - 0.024, 2);
    return std::sqrt(sq / static_cast<double>(cells.size()));
}

// 95th percentile distance to the true surfaces of the map points inside a box.
double P95Inside(const std::vector<Eigen::Vector3d>& points, const recording::Scene& scene,
                 const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    std::vector<Eigen::Vector3d> inside;
    for (const auto& p : points) {
        if ((p.array() >= lo.array()).all() && (p.array() <= hi.array()).all()) inside.push_back(p);
    }
    EXPECT_GT(inside.size(), 500u);
    return mapping::CompareToScene(inside, scene).p95_m;
}

TEST(CliMap, Fig2KeepsTheLedgeTruckCinderBlocksAndMatRidge) {
    mapping::MappingOverrides overrides;
    overrides.prior_sd_m = 0.03;
    overrides.differential_sd_m = 0.05;
    const auto mapped = mapping::MapRecording(SweepRecording(), overrides, {0.03, 0.0, 1});
    const auto before = mapping::WorldPoints(mapped.source.input, mapped.source.input.measured);
    const auto after = mapping::WorldPoints(mapped.source.input, mapped.result.poses);
    const recording::Scene scene = recording::ReadScene(SweepRecording() / "scene.json");

    // The ridge of the overlapping mats: height error under 1 cm.
    EXPECT_GT(RidgeHeightRms(before), 0.015);
    EXPECT_LT(RidgeHeightRms(after), 0.01);
    // The ledge (the 0.5 m step at y = 1.9 between the roof and the brick ledge): not smeared.
    const double ledge_before = P95Inside(before, scene, {3.3, 1.7, 0.3}, {4.3, 2.1, 1.2});
    const double ledge_after = P95Inside(after, scene, {3.3, 1.7, 0.3}, {4.3, 2.1, 1.2});
    EXPECT_LT(ledge_after, 0.03);
    EXPECT_LT(ledge_after, 0.7 * ledge_before);
    // The truck and the row of cinder blocks.
    EXPECT_LT(P95Inside(after, scene, {2.2, 3.55, 0.02}, {3.1, 4.05, 0.6}), 0.035);
    EXPECT_LT(P95Inside(after, scene, {2.0, 2.55, 0.02}, {3.2, 2.85, 0.6}), 0.035);
}

// A public log, what published scan matching reached on it (Kuemmerle et al. 2009 on the
// benchmark's relations: tests/data/lms-public/PROVENANCE.md) and what we measured on relations
// built from its GMapping poses (docs/mapping.md), with a margin: a regression bound on stored
// logs.
struct PublicLog {
    const char* name;
    const char* path;  // under tests/data/lms-public
    int relations;     // one_step
    double published_m;
    double one_step_max_m;
    double within_max_m;
    double of_odometry;                // the estimate's share of odometry's error, at most
    const char* clock_from = nullptr;  // a timed log of the same run, for a log without a clock
};

void PrintTo(const PublicLog& log, std::ostream* os) { *os << log.name; }

class CliMapPublicLog : public ::testing::TestWithParam<PublicLog> {};

INSTANTIATE_TEST_SUITE_P(
    Logs, CliMapPublicLog,
    ::testing::Values(
        PublicLog{"Intel", "intel-lab/intel-corrected.log.gz", 909, 0.220, 0.035, 0.045, 0.5},
        PublicLog{"Aces", "aces/aces-corrected.log.gz", 439, 0.173, 0.05, 0.065, 0.6},
        PublicLog{"Csail", "mit-csail/csail-corrected.log.gz", 405, 0.106, 0.042, 0.09, 0.35,
                  "mit-csail/mit-cscail.log"},
        PublicLog{"Fr079", "fr079/freiburg-079-corrected.log.gz", 4790, 0.258, 0.03, 0.06, 0.9}),
    [](const ::testing::TestParamInfo<PublicLog>& info) { return std::string(info.param.name); });

TEST_P(CliMapPublicLog, StaysWithinItsMeasuredRelationErrorAndBelowOdometry) {
    const PublicLog& log = GetParam();
    TempDir dir(std::string("cli-map-") + log.name);
    const auto file = TestData(std::string("lms-public/") + log.path);
    std::vector<std::string> import{"import-carmen", file.string(), "--out",
                                    (dir / "rec").string()};
    if (log.clock_from != nullptr) {
        import.push_back("--clock-from");
        import.push_back(TestData(std::string("lms-public/") + log.clock_from).string());
    }
    ASSERT_EQ(RunSistr(import).status, 0);
    const auto result = RunSistr({"map-eval", (dir / "rec").string(), "--reference",
                                  (dir / "rec" / "carmen_poses.csv").string(), "--json",
                                  (dir / "eval.json").string()});
    ASSERT_EQ(result.status, 0) << result.err;
    const json eval = ReadJson(dir / "eval.json");
    EXPECT_EQ(eval["results"]["one_step"]["estimate"]["relations"].get<int>(), log.relations);
    for (const char* set : {"one_step", "within_max_dt"}) {
        const json& r = eval["results"][set];
        const double mapped = r["estimate"]["abs_trans_m"][0].get<double>();
        EXPECT_LT(mapped, std::string(set) == "one_step" ? log.one_step_max_m : log.within_max_m)
            << set;
        EXPECT_LT(mapped, log.of_odometry * r["odometry"]["abs_trans_m"][0].get<double>()) << set;
        EXPECT_LT(r["estimate"]["abs_rot_deg"][0].get<double>(),
                  r["odometry"]["abs_rot_deg"][0].get<double>())
            << set;
        // Below the published scan-matching figure (their relations, not ours).
        EXPECT_LT(mapped, log.published_m) << set;
    }
    // Issue 21: where drift shows, the consistent map stays below the odometry too.
    for (const char* set : {"within_100s", "whole_run"}) {
        const json& r = eval["results"][set];
        EXPECT_LT(r["estimate"]["abs_trans_m"][0].get<double>(),
                  r["odometry"]["abs_trans_m"][0].get<double>())
            << set;
    }
}

// Issue 21's sharpness: the aligned map draws each wall once, so it fills no more 5 cm cells than
// the map on the odometry.
TEST_P(CliMapPublicLog, IsNoLessCrispAfterAlignmentThanOnTheOdometry) {
    const PublicLog& log = GetParam();
    TempDir dir(std::string("cli-map-sharp-") + log.name);
    std::vector<std::string> import{"import-carmen",
                                    TestData(std::string("lms-public/") + log.path).string(),
                                    "--out", (dir / "rec").string()};
    if (log.clock_from != nullptr) {
        import.push_back("--clock-from");
        import.push_back(TestData(std::string("lms-public/") + log.clock_from).string());
    }
    ASSERT_EQ(RunSistr(import).status, 0);
    const auto map = RunSistr({"map", (dir / "rec").string(), "--out", (dir / "map").string()});
    ASSERT_EQ(map.status, 0) << map.err;
    const json sharpness = ReadJson(dir / "map" / "map.json")["sharpness"];
    EXPECT_EQ(sharpness["grid"], "x-y");
    const auto before = sharpness["occupied_cells_before"].get<std::size_t>();
    const auto after = sharpness["occupied_cells_after"].get<std::size_t>();
    std::cout << log.name << ": occupied 5 cm cells " << before << " -> " << after << "\n";
    EXPECT_LE(after, before);
    EXPECT_GT(after, 1000u);
}

TEST(CliMap, APlanarLogStatesItsPairSearchAndPointToLineBInMapJson) {
    TempDir dir("cli-map-planar-json");
    const auto log = TestData("lms-public/aces/aces-corrected.log.gz");
    ASSERT_EQ(RunSistr({"import-carmen", log.string(), "--out", (dir / "rec").string()}).status, 0);
    const auto searched =
        RunSistr({"map", (dir / "rec").string(), "--out", (dir / "searched").string()});
    ASSERT_EQ(searched.status, 0) << searched.err;
    const json on = ReadJson(dir / "searched" / "map.json");
    EXPECT_EQ(on["config"]["dof"], "planar");
    EXPECT_DOUBLE_EQ(on["config"]["pair_search_rad"].get<double>(), 0.8);
    EXPECT_DOUBLE_EQ(on["config"]["point_normal_sd_m"].get<double>(), 0.03);
    // ACES' odometry is off by degrees in its turns: some pairs start elsewhere, most do not.
    EXPECT_GT(on["pairs_reoriented"].get<int>(), 10);
    EXPECT_LT(on["pairs_reoriented"].get<int>(), on["scans"].get<int>() / 2);
    EXPECT_GT(on["timing"]["pair_search_s"].get<double>(), 0.0);
    EXPECT_NE(searched.out.find("pair search"), std::string::npos) << searched.out;
    // A log without a scene or added noise has nothing to compare with: the report says so.
    const std::string page = ReadText(dir / "searched" / "map.html");
    EXPECT_NE(page.find("No evaluation: the recording has no scene"), std::string::npos);
    const std::string reoriented = "<tr><th>pairs re-oriented by the yaw search</th><td>" +
                                   on["pairs_reoriented"].dump() + "</td>";
    EXPECT_NE(page.find(reoriented), std::string::npos) << reoriented;

    const auto local = RunSistr({"map", (dir / "rec").string(), "--out", (dir / "local").string(),
                                 "--pair-search-rad", "0", "--point-normal-sd-m", "0"});
    ASSERT_EQ(local.status, 0) << local.err;
    const json off = ReadJson(dir / "local" / "map.json");
    EXPECT_EQ(off["pairs_reoriented"].get<int>(), 0);
    EXPECT_EQ(off["timing"]["pair_search_s"].get<double>(), 0.0);
    EXPECT_EQ(off["config"]["point_normal_sd_m"].get<double>(), 0.0);
}

TEST(CliMap, APairSearchAskedOfASixDofRecordingIsAWarning) {
    TempDir dir("cli-map-6dof-search");
    const auto result = RunSistr({"map", SweepRecording().string(), "--out", (dir / "map").string(),
                                  "--pair-search-rad", "0.5", "--max-iterations", "1"});
    ASSERT_EQ(result.status, 0) << result.err;
    EXPECT_NE(
        result.err.find("warning: pair_search_rad (--pair-search-rad) 0.5 is for planar mapping"),
        std::string::npos)
        << result.err;
    const json map = ReadJson(dir / "map" / "map.json");
    EXPECT_EQ(map["config"]["dof"], "6dof");
    EXPECT_DOUBLE_EQ(map["config"]["pair_search_rad"].get<double>(), 0.0);
    EXPECT_EQ(map["pairs_reoriented"].get<int>(), 0);
    ASSERT_FALSE(map["warnings"].empty());
    EXPECT_NE(map["warnings"].back().get<std::string>().find("is for planar mapping"),
              std::string::npos);
    // Without the option there is no such warning.
    const auto plain = RunSistr({"map", SweepRecording().string(), "--out",
                                 (dir / "plain").string(), "--max-iterations", "1"});
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(plain.err.find("pair_search_rad"), std::string::npos) << plain.err;
}

// The link options reach the mapper: map.json's config states them, and a shorter gap links
// scans nearer in time (the sweep's pass is short: at the default 5 s it may link nothing).
TEST(CliMap, TheLinkOptionsAreStatedInMapJsonAndChangeTheLinks) {
    TempDir dir("cli-map-link-options");
    const auto tuned =
        RunSistr({"map", SweepRecording().string(), "--out", (dir / "tuned").string(),
                  "--link-every", "7", "--links-per-scan", "3", "--link-max-distance", "2.5",
                  "--link-min-overlap", "0.4", "--link-min-gap", "0.5", "--max-iterations", "2"});
    ASSERT_EQ(tuned.status, 0) << tuned.err;
    const json config = ReadJson(dir / "tuned" / "map.json")["config"];
    EXPECT_EQ(config["link_every"].get<int>(), 7);
    EXPECT_EQ(config["links_per_scan"].get<int>(), 3);
    EXPECT_DOUBLE_EQ(config["link_max_distance_m"].get<double>(), 2.5);
    EXPECT_DOUBLE_EQ(config["link_min_overlap"].get<double>(), 0.4);
    EXPECT_DOUBLE_EQ(config["link_min_gap_s"].get<double>(), 0.5);
    const json links = ReadJson(dir / "tuned" / "map.json")["links"]["list"];
    ASSERT_FALSE(links.empty());
    double shortest = 1e9;
    for (const json& link : links) {
        EXPECT_EQ(link["b"].get<int>() % 7, 0) << link.dump();
        const double dt = link["t_b"].get<double>() - link["t_a"].get<double>();
        EXPECT_GE(dt, 0.5 - 1e-9) << link.dump();
        shortest = std::min(shortest, dt);
    }
    EXPECT_LT(shortest, 5.0);
    const auto bad = RunSistr({"map", SweepRecording().string(), "--out", (dir / "bad").string(),
                               "--link-min-gap", "-1"});
    EXPECT_NE(bad.status, 0);
    EXPECT_NE(bad.err.find("--link-min-gap"), std::string::npos) << bad.err;
}

TEST(CliMap, RefusesARecordingWhoseScansAreAllNoReturn) {
    TempDir dir("cli-map-empty");
    std::filesystem::copy(SweepRecording(), dir / "rec", std::filesystem::copy_options::recursive);
    std::ifstream in(SweepRecording() / "scans.csv");
    std::ofstream out(dir / "rec" / "scans.csv");
    std::string line;
    std::getline(in, line);
    out << line << "\n";
    const auto beams = std::count(line.begin(), line.end(), ',');
    while (std::getline(in, line)) {
        out << line.substr(0, line.find(','));
        for (long b = 0; b < beams; ++b) out << ",0";
        out << "\n";
    }
    out.close();
    const auto result = RunSistr({"map", (dir / "rec").string(), "--out", (dir / "map").string()});
    EXPECT_EQ(result.status, 1);
    EXPECT_NE(result.err.find("or more returns (all beams no-return?)"), std::string::npos)
        << result.err;
}

TEST(CliMap, RefusesANaNEncoderPoseNamingTheLine) {
    TempDir dir("cli-map-nan");
    std::filesystem::copy(SweepRecording(), dir / "rec", std::filesystem::copy_options::recursive);
    std::ifstream in(SweepRecording() / "gantry.csv");
    std::ofstream out(dir / "rec" / "gantry.csv");
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (number == 5) line = line.substr(0, line.rfind(',')) + ",nan";
        out << line << "\n";
    }
    out.close();
    const auto result = RunSistr({"map", (dir / "rec").string(), "--out", (dir / "map").string()});
    EXPECT_EQ(result.status, 1);
    EXPECT_NE(result.err.find("gantry.csv"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("line 5"), std::string::npos) << result.err;
}

}  // namespace
}  // namespace sistr::testing
