// map.json read back: what the writer was given comes back exactly, writing what was read
// reproduces the file byte for byte, and a missing or mistyped field is named with the file.
#include "sistr/mapping/map_result.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "file_text.hpp"
#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::mapping {
namespace {

using sistr::testing::FileText;
using sistr::testing::TempDir;

// Every optional part present, numbers that need all 17 digits, a planar configuration.
MapResult FullResult() {
    MapResult r;
    r.recording = "runs/intel";
    AlignmentSummary& a = r.alignment;
    a.scans = 2672;
    a.config = MappingConfig::PlanarOdometry();
    a.config.pair_search_rad = 0.8;
    a.config.prior_sd_m = 0.1 / 3.0;
    a.converged = true;
    a.config.patch_root_m = 1.5;
    a.config.patch_rounds = 2;
    a.iterations = {{1234.5678901234567, 0.0, 12.25, 1222.3, 5000, 17, 0, 0.125, 0.25, 33.75},
                    {1200.0, 0.0, 11.0, 1189.0, 5010, 7, 2, 0.1, 0.0}};
    a.consecutive_pairs = 2600;
    a.surface_patches = 14;
    a.patch_observations = 116850;
    a.links = {{{10, 900, 180.5, 0.75, 40, 45, false}, 2.0, 182.5, 1.0, 2.0, 1.25, 2.5},
               {{15, 1200, 240.0, 0.5, 3, 45, true}, 3.0, 243.0, -1.0, 0.5, -1.5, 0.25}};
    a.pairs_reoriented = 3;
    a.timing = {0.14, 0.15, 0.15, 0.02, 0.65, 4110.7692307692305, 0.375};
    a.warnings = {"509 scans fall in gaps", "a second warning"};
    r.points = 481234;
    r.files.report = "page.html";
    r.sharpness = {0.05, true, 123456, 98765};
    r.elevation = {0.05, 640, 480, -12.3456789, 7.5, -0.125, 2.75};
    r.added_position_noise = PositionNoise{0.03, 2.5, 18446744073709551615ull};
    PoseError before;
    before.rms_translation_m = 0.0447;
    before.rms_xyz_m[0] = 0.03, before.rms_xyz_m[1] = 0.02, before.rms_xyz_m[2] = 0.01;
    before.rms_rotation_rad = 1e-3;
    PoseError after = before;
    after.rms_translation_m = 0.0271;
    r.evaluation.pose_error_vs_encoders = BeforeAfter<PoseError>{before, after};
    r.evaluation.map_error_vs_scene =
        BeforeAfter<MapError>{{1000, 0.0382, 0.0515, 0.03}, {1000, 0.0221, 0.0221, 0.02}};
    return r;
}

TEST(MapResult, ReadsBackWhatWasWrittenAndRewritesTheSameBytes) {
    TempDir dir("map-result");
    const MapResult written = FullResult();
    WriteMapJson(written, dir / "map.json");
    const MapResult read = ReadMapJson(dir / "map.json");
    EXPECT_EQ(read.recording, written.recording);
    EXPECT_EQ(read.alignment.scans, 2672u);
    EXPECT_EQ(read.alignment.config.dof, MappingDof::kPlanar);
    EXPECT_FALSE(read.alignment.config.use_pose_prior);
    EXPECT_EQ(read.alignment.config.prior_sd_m, 0.1 / 3.0);
    EXPECT_EQ(read.alignment.config.pair_search_rad, 0.8);
    ASSERT_EQ(read.alignment.iterations.size(), 2u);
    EXPECT_EQ(read.alignment.iterations[0].nll, 1234.5678901234567);
    EXPECT_EQ(read.alignment.iterations[0].outliers, 17u);
    EXPECT_EQ(read.alignment.timing.scans_per_s, 4110.7692307692305);
    EXPECT_EQ(read.alignment.config.links, MappingLinks::kConsistent);
    EXPECT_EQ(read.alignment.consecutive_pairs, 2600u);
    EXPECT_EQ(read.alignment.surface_patches, 14u);
    EXPECT_EQ(read.alignment.patch_observations, 116850u);
    EXPECT_EQ(read.alignment.config.patch_root_m, 1.5);
    EXPECT_EQ(read.alignment.config.patch_rounds, 2);
    EXPECT_EQ(read.alignment.iterations[0].nll_patches, 33.75);
    EXPECT_EQ(read.alignment.timing.patch_search_s, 0.375);
    ASSERT_EQ(read.alignment.links.size(), 2u);
    EXPECT_EQ(read.alignment.links[1].link.b, 1200u);
    EXPECT_TRUE(read.alignment.links[1].link.rejected);
    EXPECT_EQ(read.alignment.links[0].y_b, 2.5);
    EXPECT_EQ(read.alignment.warnings, written.alignment.warnings);
    EXPECT_EQ(read.files.report, "page.html");
    EXPECT_TRUE(read.sharpness.planar);
    EXPECT_EQ(read.sharpness.after, 98765u);
    EXPECT_EQ(read.elevation.origin_x_m, -12.3456789);
    EXPECT_EQ(read.elevation.rows, 480);
    ASSERT_TRUE(read.added_position_noise.has_value());
    EXPECT_EQ(read.added_position_noise->seed, 18446744073709551615ull);
    ASSERT_TRUE(read.evaluation.pose_error_vs_encoders.has_value());
    EXPECT_EQ(read.evaluation.pose_error_vs_encoders->after.rms_translation_m, 0.0271);
    ASSERT_TRUE(read.evaluation.map_error_vs_scene.has_value());
    EXPECT_EQ(read.evaluation.map_error_vs_scene->before.points, 1000u);

    WriteMapJson(read, dir / "again.json");
    EXPECT_EQ(FileText(dir / "again.json"), FileText(dir / "map.json"));
}

TEST(MapResult, AnEvaluationOfNothingAndNoNoiseStayAbsent) {
    TempDir dir("map-result-bare");
    MapResult bare;
    bare.alignment.config = MappingConfig::Rotorcraft();
    bare.alignment.config.pair_search_rad = 0.5;  // a 6-DOF map searches no pairs: written as 0
    WriteMapJson(bare, dir / "map.json");
    const MapResult read = ReadMapJson(dir / "map.json");
    EXPECT_FALSE(read.added_position_noise.has_value());
    EXPECT_FALSE(read.evaluation.pose_error_vs_encoders.has_value());
    EXPECT_FALSE(read.evaluation.map_error_vs_scene.has_value());
    EXPECT_EQ(read.alignment.config.pair_search_rad, 0.0);
    EXPECT_NE(FileText(dir / "map.json").find("\"evaluation\": {}"), std::string::npos);
}

TEST(MapResult, AMapJsonFromBeforeTheSurfacePatchesReadsAsAMapWithout) {
    TempDir dir("map-result-before-patches");
    WriteMapJson(FullResult(), dir / "map.json");
    nlohmann::json json = nlohmann::json::parse(FileText(dir / "map.json"));
    for (const char* key :
         {"patch_root_m", "patch_least_m", "patch_planar_rms_m", "patch_planar_max_m",
          "patch_min_span_s", "patch_merge_angle_rad", "patch_point_sd_m", "patch_rounds"})
        json["config"].erase(key);
    json["links"].erase("surface_patches");
    json["links"].erase("patch_observations");
    json["timing"].erase("patch_search_s");
    for (auto& it : json["iterations"]) it.erase("nll_patches");
    std::ofstream(dir / "old.json") << json.dump(2);
    const MapResult read = ReadMapJson(dir / "old.json");
    EXPECT_EQ(read.alignment.config.patch_root_m, 0.0);
    EXPECT_EQ(read.alignment.surface_patches, 0u);
    EXPECT_EQ(read.alignment.iterations[0].nll_patches, 0.0);
    EXPECT_EQ(read.alignment.consecutive_pairs, 2600u);
}

// The error ReadMapJson gives for map.json's text with `from` replaced by `to`.
std::string ErrorAfterReplacing(const TempDir& dir, const std::string& from,
                                const std::string& to) {
    WriteMapJson(FullResult(), dir / "good.json");
    std::string text = FileText(dir / "good.json");
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const auto file = dir.Write("bad.json", text);
    try {
        ReadMapJson(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "(read without an error)";
}

TEST(MapResult, AMissingOrMistypedFieldIsNamedWithTheFile) {
    TempDir dir("map-result-bad");
    const std::string file = (dir / "bad.json").string();
    EXPECT_EQ(ErrorAfterReplacing(dir, "\"total_s\"", "\"total\""),
              file + ": /timing/total_s is missing");
    EXPECT_EQ(ErrorAfterReplacing(dir, "\"rows\": 480", "\"rows\": \"480\""),
              file + ": /elevation/rows is \"480\", expected a whole number");
    EXPECT_EQ(ErrorAfterReplacing(dir, "\"converged\": true", "\"converged\": 1"),
              file + ": /converged is 1, expected true or false");
    EXPECT_EQ(ErrorAfterReplacing(dir, "\"outliers\": 17", "\"outliers\": -17"),
              file + ": /iterations/0/outliers is -17, expected a whole number >= 0");
    EXPECT_EQ(ErrorAfterReplacing(dir, "\"dof\": \"planar\"", "\"dof\": \"3dof\""),
              file + ": /config/dof is \"3dof\", expected \"6dof\" or \"planar\"");
    EXPECT_EQ(ErrorAfterReplacing(dir, "sistr-map/1", "sistr-map/2"),
              file + ": /format is \"sistr-map/2\", expected \"sistr-map/1\"");
}

TEST(MapResult, AFileThatIsNotJsonOrNotThereIsNamed) {
    TempDir dir("map-result-file");
    const auto text = dir.Write("text.json", "poses.csv, not JSON\n");
    try {
        ReadMapJson(text);
        FAIL() << "read a text file";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()).rfind(text.string() + ": not JSON", 0), 0u) << e.what();
    }
    try {
        ReadMapJson(dir / "absent.json");
        FAIL() << "read a file that is not there";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), (dir / "absent.json").string() + ": cannot open");
    }
}

}  // namespace
}  // namespace sistr::mapping
