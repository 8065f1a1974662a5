// Where the landing-zone analysis gets its points: recordings projected per spec sections 1-2
// without their scene, and the per-scan flatness check of the field test (PLY maps:
// tests/recording/ply_points_test.cpp).
#include "sistr/landing/landing_point_cloud.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "landing_terrain.hpp"
#include "sistr/core/error.hpp"
#include "sistr/landing/landing_scan_flatness.hpp"
#include "temp_dir.hpp"

namespace sistr::landing {
namespace {

using sistr::testing::TempDir;
using test::Contains;

// A recording by hand: two gantry samples, two scans; its scene.json is not JSON at all, so
// reading it would fail: the projection must never look at it.
void WriteRecording(const std::filesystem::path& dir) {
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "recording.json")
        << R"({"format": "sistr-recording/1", "name": "by-hand", "sensor": {"model": "LMS200", "fov_deg": 180.0,)"
           R"( "res_deg": 1.0, "units": "mm", "max_range_m": 8.0, "mount": {"xyz": [0.0, 0.0, 0.1],)"
           R"( "rpy": [0.0, 1.5707963267948966, 0.0]}}, "scene": "scene.json"})";
    std::ofstream(dir / "scene.json") << "this is not a scene";
    std::ofstream g(dir / "gantry.csv");
    g << "t,cmd_x,cmd_y,cmd_z,cmd_roll,cmd_pitch,cmd_yaw,enc_x,enc_y,enc_z,enc_roll,enc_pitch,enc_"
         "yaw\n";
    g << "0.0,1,2,3,0,0,0,1,2,3,0,0,0\n";
    g << "1.0,2,2,3,0,0,0.2,2,2,3,0,0,0.2\n";
    g.close();
    std::ofstream s(dir / "scans.csv");
    s << "t";
    for (int i = 0; i < 181; ++i) s << ",r" << i;
    s << "\n";
    for (double t : {0.25, 0.5, 1.5}) {
        s << t;
        for (int i = 0; i < 181; ++i) s << ',' << (i == 90 ? 2900 : i == 0 ? 1000 : 0);
        s << "\n";
    }
}

TEST(LandingRecordingPointCloud,
     ProjectsEachReturnFromTheInterpolatedEncoderPoseAndNeverReadsTheScene) {
    TempDir dir("lz-rec");
    WriteRecording(dir.Path());
    const RecordingPointCloud cloud = ReadRecordingPointCloud(dir.Path(), {}, ScanPoses::kEncoder);
    // The scan at 1.5 s lies after the last gantry sample: not placed.
    ASSERT_EQ(cloud.scans.size(), 2u);
    ASSERT_EQ(cloud.Points(), 4u);  // beams 0 and 90 of each scan; the rest are no-returns
    EXPECT_NEAR(cloud.angular_resolution_rad, M_PI / 180.0, 1e-15);
    EXPECT_NEAR(cloud.mean_range_m, (2.9 + 1.0) / 2.0, 1e-12);
    // Scan at 0.25 s: carriage at x 1.25, yaw 0.05; mount 0.1 m up in C; the middle beam points
    // straight down: p = t_WC + R_WC t_CS + 2.9 m down.
    const ProjectedScan& s0 = cloud.scans[0];
    EXPECT_NEAR((s0.sensor_w - Eigen::Vector3d(1.25, 2.0, 3.1)).norm(), 0.0, 1e-12);
    ASSERT_EQ(s0.beams[1], 90);
    EXPECT_NEAR((s0.points_w[1] - Eigen::Vector3d(1.25, 2.0, 0.2)).norm(), 0.0, 1e-12);
    // Beam 0 looks right (-y of S); with the sensor's y along W's yaw-rotated y, 1 m out.
    const double yaw = 0.05;
    EXPECT_NEAR(
        (s0.points_w[0] - Eigen::Vector3d(1.25 + std::sin(yaw), 2.0 - std::cos(yaw), 3.1)).norm(),
        0.0, 1e-12);
    // The window keeps scans with t in [from, to).
    EXPECT_EQ(
        ReadRecordingPointCloud(dir.Path(), {0.3, std::nullopt}, ScanPoses::kEncoder).scans.size(),
        1u);
}

ProjectedScan FlatScan(double height_m, const std::function<double(double)>& ground) {
    ProjectedScan scan;
    scan.sensor_w = {0.0, 0.0, height_m};
    scan.R_WS << 0, 0, 1, 0, 1, 0, -1, 0, 0;  // Ry(pi/2): S's x down, y along W's y
    for (int i = 0; i <= 360; ++i) {
        const double s = height_m * std::tan((i - 180) * 0.25 * M_PI / 180.0);
        scan.points_w.emplace_back(0.0, s, ground(s));
    }
    return scan;
}

TEST(LandingScanFlatness, FlatGroundBeneathIsFlatAndAnObstacleBesideIsMarkedOnItsSide) {
    // Ground 0 everywhere, a 1.2 m "plume" on the right (s < -1.3), beyond the rotor's radius.
    const ScanFlatness f =
        CheckScanFlatness(FlatScan(2.5, [](double s) { return s < -1.3 && s > -1.7 ? 1.2 : 0.0; }));
    EXPECT_TRUE(f.flat) << f.why;
    EXPECT_NEAR(f.slope_deg, 0.0, 1e-9);
    for (std::size_t i = 0; i < f.s_m.size(); ++i)
        EXPECT_EQ(f.above_ground[i] != 0, f.s_m[i] < -1.3 && f.s_m[i] > -1.7);
}

TEST(LandingScanFlatness, ABoxOrASlopeBeneathIsNotFlat) {
    const ScanFlatness box = CheckScanFlatness(
        FlatScan(2.5, [](double s) { return std::abs(s - 0.5) < 0.2 ? 0.3 : 0.0; }));
    EXPECT_FALSE(box.flat);
    EXPECT_TRUE(Contains(box.why, "off the ground line")) << box.why;
    const ScanFlatness slope = CheckScanFlatness(FlatScan(2.5, [](double s) { return 0.25 * s; }));
    EXPECT_FALSE(slope.flat);
    EXPECT_NEAR(slope.slope_deg, std::atan(0.25) * 180.0 / M_PI, 1e-9);
    EXPECT_TRUE(Contains(slope.why, "slopes")) << slope.why;
}

}  // namespace
}  // namespace sistr::landing
