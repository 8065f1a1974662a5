// Landing zones on terrains whose answer is known: tilted planes, a pad among blocks, pads just
// wider and narrower than the rotor, unknown ground, and bad input.
#include "sistr/landing/landing_zone.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landing_terrain.hpp"
#include "sistr/core/error.hpp"

namespace sistr::landing {
namespace {

using test::Contains;
using test::SampleTerrain;
using test::TerrainSampling;

LandingZoneConfig Sr100(double cell_m = 0.05) {
    LandingZoneConfig config;
    config.cell_m = cell_m;
    return config;
}

class TiltedPlane : public ::testing::TestWithParam<double> {};

TEST_P(TiltedPlane, SlopeIsThePlanesTiltAtEveryWholeWindowAndDecidesTheSite) {
    const double tilt_deg = GetParam();
    const double g = std::tan(tilt_deg * M_PI / 180.0);
    // Tilted about a diagonal: the slope shows in both plane coefficients.
    const double gx = g * std::cos(0.6), gy = g * std::sin(0.6);
    TerrainSampling s;
    s.x1 = s.y1 = 4.0;
    const LandingZone zone = FindLandingZone(
        SampleTerrain([&](double x, double y) { return gx * x + gy * y; }, s), Sr100());
    int whole = 0;
    for (const WindowPlane& p : zone.planes.planes) {
        if (!p.full) continue;
        ++whole;
        ASSERT_NEAR(p.IncidenceRad() * 180.0 / M_PI, tilt_deg, 1e-9);
    }
    EXPECT_GT(whole, 100);
    const bool within_limit = tilt_deg <= zone.config.platform.max_slope_deg;
    ASSERT_EQ(zone.site.found, within_limit) << zone.site.reason;
    if (within_limit) {
        EXPECT_NEAR(zone.site.slope_deg, tilt_deg, 1e-9);
        EXPECT_NEAR(zone.site.roughness_m, 0.0, 1e-9);
        EXPECT_NEAR(zone.site.z_m, gx * zone.site.x_m + gy * zone.site.y_m, 1e-9);
        EXPECT_EQ(zone.site.margin_to, "map edge");  // the terrain is its plane everywhere
    } else {
        EXPECT_TRUE(Contains(zone.site.reason, "steeper than 10.0 deg")) << zone.site.reason;
    }
}

INSTANTIATE_TEST_SUITE_P(Tilts, TiltedPlane, ::testing::Values(0.0, 4.0, 9.5, 12.0, 25.0));

TEST(LandingZone, FindsTheOnlyPadAmongBlocksAtItsCentre) {
    const double cx = 5.25, cy = 3.25, pad = 2.3;
    TerrainSampling s;
    s.x1 = s.y1 = 8.5;
    s.noise_sd_m = 0.005;
    const LandingZone zone =
        FindLandingZone(SampleTerrain(test::ClutterWithPad(cx, cy, pad), s), Sr100());
    ASSERT_TRUE(zone.site.found) << zone.site.reason;
    // Only centres within (pad - rotor) / 2 = 0.15 m of the pad's centre keep the disc on it.
    EXPECT_LE(std::abs(zone.site.x_m - cx), 0.15 + 1e-9);
    EXPECT_LE(std::abs(zone.site.y_m - cy), 0.15 + 1e-9);
    EXPECT_LT(zone.site.slope_deg, 1.0);
    EXPECT_LT(zone.site.roughness_m, 0.03);
    // The margin is what is left between the disc and the pad's edge (cells of 5 cm).
    const double edge =
        0.5 * pad - std::max(std::abs(zone.site.x_m - cx), std::abs(zone.site.y_m - cy));
    EXPECT_NEAR(zone.site.margin_m, edge - 1.0, 0.05 + 1e-9);
    EXPECT_EQ(zone.site.margin_to, "cell off the plane");
}

TEST(LandingZone, RejectsAPadFivePercentNarrowerThanTheRotorAndAcceptsOneFivePercentWider) {
    TerrainSampling s;
    s.x1 = s.y1 = 8.5;
    const LandingZone narrow =
        FindLandingZone(SampleTerrain(test::ClutterWithPad(4.25, 4.25, 1.9), s), Sr100());
    EXPECT_FALSE(narrow.site.found);
    EXPECT_TRUE(Contains(narrow.site.reason, "no site fits the 2.00 m rotor"))
        << narrow.site.reason;
    const LandingZone wide =
        FindLandingZone(SampleTerrain(test::ClutterWithPad(4.25, 4.25, 2.1), s), Sr100());
    ASSERT_TRUE(wide.site.found) << wide.site.reason;
    EXPECT_NEAR(wide.site.x_m, 4.25, 0.05 + 1e-9);
    EXPECT_NEAR(wide.site.y_m, 4.25, 0.05 + 1e-9);
}

TEST(LandingZone, NeverChoosesUnknownGround) {
    // A wide flat area with no returns at all (never seen), and a small seen pad among blocks.
    const auto clutter = test::ClutterWithPad(2.0, 6.0, 2.3);
    const auto unseen = [](double x, double y) { return x > 4.0 && y < 4.5; };
    const auto terrain = [&](double x, double y) { return unseen(x, y) ? 0.0 : clutter(x, y); };
    TerrainSampling s;
    s.x1 = s.y1 = 8.5;
    s.hole = unseen;
    const LandingZone zone = FindLandingZone(SampleTerrain(terrain, s), Sr100());
    ASSERT_TRUE(zone.site.found) << zone.site.reason;
    EXPECT_NEAR(zone.site.x_m, 2.0, 0.15 + 1e-9);
    EXPECT_NEAR(zone.site.y_m, 6.0, 0.15 + 1e-9);
    // Every cell of the chosen disc is known.
    const int k = zone.half_window_cells;
    for (int dr = -k; dr <= k; ++dr) {
        for (int dc = -k; dc <= k; ++dc) {
            if (dr * dr + dc * dc > k * k) continue;
            ASSERT_TRUE(zone.grid.Known(zone.site.row + dr, zone.site.col + dc));
        }
    }

    // Without the pad nothing is left: the unseen flat area is not offered instead.
    const auto blocks = test::ClutterWithPad(2.0, 6.0, 0.0);
    const LandingZone none = FindLandingZone(
        SampleTerrain([&](double x, double y) { return unseen(x, y) ? 0.0 : blocks(x, y); }, s),
        Sr100());
    EXPECT_FALSE(none.site.found);
}

TEST(LandingZone, PrefersTheMiddleOfAPadWiderThanTheRotor) {
    // A 4 m pad: safe everywhere within 1 m of its centre; clearance decides, and the centre
    // is the one place at least 2 m from every block.
    TerrainSampling s;
    s.x1 = s.y1 = 8.5;
    s.noise_sd_m = 0.005;
    const LandingZone zone =
        FindLandingZone(SampleTerrain(test::ClutterWithPad(4.0, 4.5, 4.0), s), Sr100());
    ASSERT_TRUE(zone.site.found) << zone.site.reason;
    EXPECT_NEAR(zone.site.x_m, 4.0, 0.1);
    EXPECT_NEAR(zone.site.y_m, 4.5, 0.1);
    EXPECT_NEAR(zone.site.margin_m, 1.0, 0.15);
}

TEST(LandingZone, AMedianCellIgnoresStraySmokeReturnsThatSinkEveryDiscOfTheMeanGrid) {
    // Flat ground seen 5 times per 5 cm cell, and one return in 100 reflected by smoke 1.5 m up:
    // nearly every disc holds a cell whose mean it lifts by 0.3 m, while a cell's median needs
    // three stray returns of five to move.
    std::mt19937 rng(15);
    std::uniform_real_distribution<double> jitter(-0.024, 0.024);
    std::bernoulli_distribution smoke(1.0 / 100.0);
    std::vector<Eigen::Vector3d> points;
    for (double y = 0.0; y <= 4.0 + 1e-9; y += 0.05) {
        for (double x = 0.0; x <= 4.0 + 1e-9; x += 0.05) {
            for (int k = 0; k < 5; ++k)
                points.emplace_back(x + jitter(rng), y + jitter(rng), smoke(rng) ? 1.5 : 0.0);
        }
    }
    LandingZoneConfig config = Sr100();
    const LandingZone mean = FindLandingZone(points, config);
    EXPECT_FALSE(mean.site.found);
    config.cell_height = CellHeight::kMedian;
    const LandingZone median = FindLandingZone(points, config);
    ASSERT_TRUE(median.site.found) << median.site.reason;
    EXPECT_NEAR(median.site.roughness_m, 0.0, 1e-12);
}

TEST(LandingZone, PapersStrideFindsThePadOnItsLattice) {
    TerrainSampling s;
    s.x1 = s.y1 = 8.5;
    LandingZoneConfig config = Sr100();
    config.paper_stride = true;
    const LandingZone zone =
        FindLandingZone(SampleTerrain(test::ClutterWithPad(5.25, 3.25, 2.3), s), config);
    EXPECT_EQ(zone.planes.stride_cells, 5);  // 2 m / 8 = 0.25 m = 5 cells
    ASSERT_TRUE(zone.site.found) << zone.site.reason;
    EXPECT_EQ(zone.site.row % 5, 0);
    EXPECT_EQ(zone.site.col % 5, 0);
    EXPECT_NEAR(zone.site.x_m, 5.25, 0.15 + 1e-9);
    EXPECT_NEAR(zone.site.y_m, 3.25, 0.15 + 1e-9);
}

TEST(LandingZone, SizesCellsFromTheScannerByEquationSix) {
    LandingZoneConfig config;
    config.scanner = ScannerGeometry{0.5 * M_PI / 180.0, 2.5};
    EXPECT_NEAR(LandingCellSize(config), 5.0 * std::tan(0.25 * M_PI / 180.0), 1e-15);
    EXPECT_NEAR(CellWidthFromScanner(1.0 * M_PI / 180.0, 10.0), 0.174537, 1e-6);
    EXPECT_TRUE(std::isinf(GridWidthFromScanner(M_PI, 2.0)));
    EXPECT_NEAR(GridWidthFromScanner(100.0 * M_PI / 180.0, 2.0),
                4.0 * std::tan(50.0 * M_PI / 180.0), 1e-12);
    EXPECT_NEAR(CellsAcrossSwath(4.0, 0.02), 200.0, 1e-12);
    EXPECT_THROW(LandingCellSize(LandingZoneConfig{}), Error);
}

// Bad input: clear errors.
std::string ErrorOf(const std::vector<Eigen::Vector3d>& points, const LandingZoneConfig& config) {
    try {
        FindLandingZone(points, config);
    } catch (const Error& e) {
        return e.what();
    }
    return "(no error)";
}

TEST(LandingZoneInput, AnEmptyMapIsAnError) {
    EXPECT_TRUE(Contains(ErrorOf({}, Sr100()), "the map has no points"));
}

TEST(LandingZoneInput, AMapSmallerThanTheRotorIsAnError) {
    TerrainSampling s;
    s.x1 = 3.0, s.y1 = 1.5;
    EXPECT_TRUE(Contains(ErrorOf(SampleTerrain([](double, double) { return 0.0; }, s), Sr100()),
                         "smaller than the rotor diameter 2.0"));
}

TEST(LandingZoneInput, ANanHeightIsAnErrorNamingThePoint) {
    TerrainSampling s;
    s.x1 = s.y1 = 3.0;
    auto points = SampleTerrain([](double, double) { return 0.0; }, s);
    points[17].z() = NAN;
    EXPECT_TRUE(Contains(ErrorOf(points, Sr100()), "point 17 has a non-finite coordinate"));
}

TEST(LandingZoneInput, ARotorDiameterOfZeroOrLessIsAnError) {
    TerrainSampling s;
    s.x1 = s.y1 = 3.0;
    const auto points = SampleTerrain([](double, double) { return 0.0; }, s);
    for (double d : {0.0, -2.0, std::nan("")}) {
        LandingZoneConfig config = Sr100();
        config.platform.rotor_diameter_m = d;
        EXPECT_TRUE(
            Contains(ErrorOf(points, config), "rotor diameter must be a finite number > 0 m"))
            << d;
    }
}

}  // namespace
}  // namespace sistr::landing
