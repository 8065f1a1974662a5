// landing_zone.json read back: the reader gives the struct the writer was given, writing what was
// read reproduces the file byte for byte, and a missing or mistyped field is named.
#include "sistr/landing/landing_zone_result.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "file_text.hpp"
#include "landing_terrain.hpp"
#include "sistr/core/error.hpp"
#include "sistr/landing/landing_zone_run.hpp"
#include "sistr/recording/ply_points.hpp"
#include "temp_dir.hpp"

namespace sistr::landing {
namespace {

using sistr::testing::FileText;
using sistr::testing::TempDir;

// Doubles compared exactly (the JSON keeps them exact); NaN equals NaN.
void ExpectSame(double a, double b, const char* what) {
    if (std::isnan(a) && std::isnan(b)) return;
    EXPECT_EQ(a, b) << what;
}

void ExpectSameResult(const LandingZoneResult& a, const LandingZoneResult& b) {
    EXPECT_EQ(a.site.found, b.site.found);
    EXPECT_EQ(a.site.reason, b.site.reason);
    ExpectSame(a.site.x_m, b.site.x_m, "x");
    ExpectSame(a.site.y_m, b.site.y_m, "y");
    ExpectSame(a.site.z_m, b.site.z_m, "z");
    ExpectSame(a.site.cost, b.site.cost, "cost");
    ExpectSame(a.site.slope_deg, b.site.slope_deg, "slope_deg");
    ExpectSame(a.site.roughness_m, b.site.roughness_m, "roughness_m");
    ExpectSame(a.site.rms_roughness_m, b.site.rms_roughness_m, "rms_roughness_m");
    ExpectSame(a.site.margin_m, b.site.margin_m, "margin_m");
    EXPECT_EQ(a.site.margin_to, b.site.margin_to);
    ExpectSame(a.site.clearance_m, b.site.clearance_m, "clearance_m");
    EXPECT_EQ(a.platform.name, b.platform.name);
    ExpectSame(a.platform.rotor_diameter_m, b.platform.rotor_diameter_m, "rotor");
    ExpectSame(a.platform.max_slope_deg, b.platform.max_slope_deg, "max_slope_deg");
    ExpectSame(a.platform.max_roughness_m, b.platform.max_roughness_m, "max_roughness_m");
    ExpectSame(a.platform.slope_weight, b.platform.slope_weight, "slope_weight");
    ExpectSame(a.platform.roughness_weight, b.platform.roughness_weight, "roughness_weight");
    ExpectSame(a.platform.clearance_weight, b.platform.clearance_weight, "clearance_weight");
    EXPECT_EQ(a.grid.cell_height, b.grid.cell_height);
    EXPECT_EQ(a.grid.rows, b.grid.rows);
    EXPECT_EQ(a.grid.cols, b.grid.cols);
    ExpectSame(a.grid.cell_m, b.grid.cell_m, "cell_m");
    EXPECT_EQ(a.grid.cell_rule, b.grid.cell_rule);
    ExpectSame(a.grid.x_mid_m, b.grid.x_mid_m, "x_mid_m");
    ExpectSame(a.grid.y_mid_m, b.grid.y_mid_m, "y_mid_m");
    EXPECT_EQ(a.grid.measured_cells, b.grid.measured_cells);
    EXPECT_EQ(a.grid.known_cells, b.grid.known_cells);
    EXPECT_EQ(a.grid.window_cells, b.grid.window_cells);
    EXPECT_EQ(a.grid.stride_cells, b.grid.stride_cells);
    EXPECT_EQ(a.points, b.points);
    EXPECT_EQ(a.files, b.files);
    EXPECT_EQ(a.source, b.source);
    ASSERT_EQ(a.pass.has_value(), b.pass.has_value());
    if (!a.pass) return;
    const PassSummary &p = *a.pass, &q = *b.pass;
    ExpectSame(p.t_from_s, q.t_from_s, "t_from_s");
    ExpectSame(p.t_to_s, q.t_to_s, "t_to_s");
    EXPECT_EQ(p.flatness.scans, q.flatness.scans);
    EXPECT_EQ(p.flatness.flat_scans, q.flatness.flat_scans);
    const HoverScanSummary &h = p.flatness.hover, &k = q.flatness.hover;
    ExpectSame(h.t, k.t, "hover t");
    EXPECT_EQ(h.flat, k.flat);
    EXPECT_EQ(h.why, k.why);
    ExpectSame(h.slope_deg, k.slope_deg, "hover slope_deg");
    ExpectSame(h.max_residual_m, k.max_residual_m, "hover max_residual_m");
    EXPECT_EQ(h.returns_beneath, k.returns_beneath);
    ExpectSame(h.sensor_x, k.sensor_x, "sensor_x");
    ExpectSame(h.sensor_y, k.sensor_y, "sensor_y");
    for (const auto& [l, m] : {std::pair{h.above_ground_left, k.above_ground_left},
                               std::pair{h.above_ground_right, k.above_ground_right}}) {
        EXPECT_EQ(l.returns, m.returns);
        ExpectSame(l.nearest_m, m.nearest_m, "nearest_m");
        ExpectSame(l.tallest_m, m.tallest_m, "tallest_m");
    }
}

TEST(LandingZoneResult, AMapsZoneReadsBackAsTheResultItWasWrittenFrom) {
    TempDir dir("lz-result");
    test::TerrainSampling s;
    s.x1 = s.y1 = 8.5;
    s.noise_sd_m = 0.005;
    recording::WritePlyPoints(dir / "pad.ply",
                              test::SampleTerrain(test::ClutterWithPad(5.25, 3.25, 2.3), s));
    const LandingZoneRun run = IdentifyAndWrite(dir / "pad.ply", LandingZoneOptions{}, dir / "out");
    ASSERT_EQ(run.entries.size(), 1u);
    const LandingZoneResult& written = run.entries[0].result;
    ASSERT_TRUE(written.site.found) << written.site.reason;
    EXPECT_EQ(written.grid.cell_rule, "rotor / 40");
    EXPECT_EQ(written.grid.cell_m, 2.0 / 40.0);
    const auto file = dir / "out" / "landing_zone.json";
    const LandingZoneResult read = ReadLandingZoneJson(file);
    ExpectSameResult(read, written);
    WriteLandingZoneJson(read, dir / "again.json");
    EXPECT_EQ(FileText(dir / "again.json"), FileText(file));
}

TEST(LandingZoneResult, APassWithoutASiteAndANanSlopeReadsBack) {
    TempDir dir("lz-result");
    LandingZoneResult r;
    r.site.reason = "no site fits the 2.00 m rotor: the map is smaller than the rotor";
    r.grid.cell_rule = "eq. (6)";
    r.grid.cell_height = CellHeight::kMedian;
    r.grid.rows = 3;
    r.grid.measured_cells = 7;
    r.points = 12;
    r.files = LandingPanelFileNames();
    r.source = "/tmp/some recording";
    PassSummary p;
    p.t_from_s = 0.1;
    p.t_to_s = 1.0 / 3.0;
    p.flatness.scans = 4;
    p.flatness.flat_scans = 1;
    p.flatness.hover.why = "fewer than 3 returns beneath";
    p.flatness.hover.slope_deg = std::nan("");
    p.flatness.hover.above_ground_right = {2, 0.75, 0.125};
    r.pass = p;
    WriteLandingZoneJson(r, dir / "p.json");
    ExpectSameResult(ReadLandingZoneJson(dir / "p.json"), r);
}

TEST(LandingZoneResult, AMissingOrMistypedFieldIsNamedWithTheFile) {
    TempDir dir("lz-result");
    LandingZoneResult r;
    r.site.reason = "none";
    WriteLandingZoneJson(r, dir / "good.json");
    std::string text = FileText(dir / "good.json");
    const auto no_cell =
        dir.Write("a.json", std::string(text).replace(text.find("\"cell_m\""), 8, "\"cell_mm\""));
    try {
        ReadLandingZoneJson(no_cell);
        FAIL() << "read a file without /grid/cell_m";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()), no_cell.string() + ": /grid/cell_m is missing");
    }
    const auto text_rows = dir.Write(
        "b.json", std::string(text).replace(text.find("\"rows\": 0"), 9, "\"rows\": \"3\""));
    try {
        ReadLandingZoneJson(text_rows);
        FAIL() << "read a string for /grid/rows";
    } catch (const Error& e) {
        EXPECT_EQ(std::string(e.what()),
                  text_rows.string() + ": /grid/rows is \"3\", expected a whole number");
    }
}

}  // namespace
}  // namespace sistr::landing
