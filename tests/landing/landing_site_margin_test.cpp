// The site among safe ones: the most margin to the nearest hazard (the middle of the clear
// area), margins within a cell of the largest counted equal and the cheapest of those taken;
// checked against brute force over every window (DiscMaxResidual, HazardMargin: every cell of
// the grid tried), and the paper's lowest-cost rule shown to miss the middle on the same pad.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <random>

#include "hazard_clearance.hpp"
#include "hazard_search.hpp"
#include "landing_site_selection.hpp"
#include "landing_terrain.hpp"
#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {
namespace {

using test::SampleTerrain;
using test::TerrainSampling;

constexpr double kCellM = 0.05;
constexpr double kRotorRadiusM = 1.0;

LandingZoneConfig Sr100AtFiveCentimetres() {
    LandingZoneConfig config;
    config.cell_m = kCellM;
    return config;
}

// Every window that passes the safety tests (whole, slope, RMS, and its rotor disc), with its
// margin and the cost of the paper's rule (site cost plus the clearance term).
struct SafeSite {
    int r, c;
    double margin_m, cost;
};

std::vector<SafeSite> SafeSitesByBruteForce(const LandingZone& zone) {
    const LandingPlatform& p = zone.config.platform;
    const std::vector<double> clearance = HazardClearanceM(zone.grid, zone.planes, p);
    std::vector<SafeSite> sites;
    for (int r = 0; r < zone.grid.rows; ++r) {
        for (int c = 0; c < zone.grid.cols; ++c) {
            const WindowPlane& plane = zone.planes.PlaneAt(r, c);
            if (!plane.valid || !plane.full ||
                plane.IncidenceRad() > p.max_slope_deg * M_PI / 180 ||
                plane.rms_m > p.max_roughness_m ||
                DiscMaxResidual(zone.grid, plane, r, c, kRotorRadiusM) > p.max_roughness_m)
                continue;
            std::string what;
            const double margin =
                HazardMargin(zone.grid, plane, r, c, kRotorRadiusM, p.max_roughness_m, what);
            const double d = clearance[zone.grid.Index(r, c)];
            const double cost =
                zone.costs.site[zone.grid.Index(r, c)] +
                p.clearance_weight * std::max(0.0, 1.0 - (d - kRotorRadiusM) / kRotorRadiusM);
            sites.push_back({r, c, margin, cost});
        }
    }
    return sites;
}

double LargestMargin(const std::vector<SafeSite>& sites) {
    double best = -INFINITY;
    for (const SafeSite& s : sites) best = std::max(best, s.margin_m);
    return best;
}

// The pad of issue 21: boxes around a clear area whose largest clear disc has 0.4 m to spare
// around the rotor, and a bay where the rotor's square window fits clear, 0.42 m off its centre.
constexpr double kCx = 4.1, kCy = 3.9;

LandingZone ClutteredPad() {
    TerrainSampling s;
    s.x1 = s.y1 = 8.0;
    s.noise_sd_m = 0.005;
    s.seed = 2;
    return FindLandingZone(SampleTerrain(test::ClearAreaWithBay(kCx, kCy, 1.4, 0.3, 1.05), s),
                           Sr100AtFiveCentimetres());
}

TEST(LandingSiteMargin, ChoosesTheMiddleOfAClearAreaALittleLargerThanTheRotor) {
    const LandingZone zone = ClutteredPad();
    ASSERT_TRUE(zone.site.found) << zone.site.reason;
    EXPECT_LE(std::hypot(zone.site.x_m - kCx, zone.site.y_m - kCy), 0.2);
    // The clear disc's radius less the rotor's, to a cell; and no safe site has more than a
    // cell more.
    EXPECT_NEAR(zone.site.margin_m, 1.4 - kRotorRadiusM, kCellM + 1e-9);
    const std::vector<SafeSite> safe = SafeSitesByBruteForce(zone);
    ASSERT_GT(safe.size(), 100u);
    EXPECT_GE(zone.site.margin_m, LargestMargin(safe) - kCellM - 1e-12);
    EXPECT_EQ(zone.site.margin_to, "cell off the plane");
}

TEST(LandingSiteMargin, ThePapersLowestCostSiteOnThatPadIsOffTheMiddleAndNearAHazard) {
    // What the site was before margins decided: the cheapest safe site, 0.39 m off the middle
    // and 6 cm from a block, where 0.4 m of margin was to be had.
    const LandingZone zone = ClutteredPad();
    const std::vector<SafeSite> safe = SafeSitesByBruteForce(zone);
    ASSERT_FALSE(safe.empty());
    const SafeSite cheapest =
        *std::min_element(safe.begin(), safe.end(), [](const SafeSite& a, const SafeSite& b) {
            return a.cost < b.cost ||
                   (a.cost == b.cost && (a.r < b.r || (a.r == b.r && a.c < b.c)));
        });
    EXPECT_GT(std::hypot(zone.grid.CellX(cheapest.c) - kCx, zone.grid.CellY(cheapest.r) - kCy),
              0.3);
    EXPECT_LT(cheapest.margin_m, 0.15);
    EXPECT_GT(LargestMargin(safe) - cheapest.margin_m, 0.25);
}

TEST(LandingSiteMargin, KeepsTheCheapestSafeSiteWhereMarginsAreWithinACellOfTheLargest) {
    // A 4.6 m pad among blocks: its middle is at least a rotor radius (the most that counts)
    // from every block, so the margin does not decide there and the paper's cheapest site of
    // those stays the site.
    TerrainSampling s;
    s.x1 = s.y1 = 9.0;
    s.noise_sd_m = 0.005;
    const LandingZone zone = FindLandingZone(SampleTerrain(test::ClutterWithPad(4.5, 4.5, 4.6), s),
                                             Sr100AtFiveCentimetres());
    ASSERT_TRUE(zone.site.found) << zone.site.reason;
    const std::vector<SafeSite> safe = SafeSitesByBruteForce(zone);
    const double enough = std::min(LargestMargin(safe), kRotorRadiusM) - kCellM;
    std::optional<SafeSite> expected;
    for (const SafeSite& site : safe) {
        if (std::min(site.margin_m, kRotorRadiusM) < enough) continue;
        if (!expected || site.cost < expected->cost) expected = site;
    }
    ASSERT_TRUE(expected);
    EXPECT_EQ(zone.site.row, expected->r);
    EXPECT_EQ(zone.site.col, expected->c);
    EXPECT_GE(zone.site.margin_m, kRotorRadiusM - kCellM);
}

TEST(LandingSiteMargin, TheNearestHazardSearchFindsTheBruteForceMarginAtRandomSites) {
    // Rolling ground with blocks and unknown patches; every site's nearest hazard (against its
    // own plane) by the distance-ordered search equals a scan of the whole grid.
    TerrainSampling s;
    s.x1 = s.y1 = 6.0;
    s.noise_sd_m = 0.01;
    s.hole = [](double x, double y) { return std::hypot(x - 2.0, y - 4.0) < 0.5; };
    const LandingZone zone =
        FindLandingZone(SampleTerrain(
                            [](double x, double y) {
                                return 0.2 * std::sin(0.9 * x) + 0.1 * std::cos(0.7 * y) +
                                       ((int(x / 0.7) + int(y / 0.9)) % 5 == 0 ? 0.25 : 0.0);
                            },
                            s),
                        Sr100AtFiveCentimetres());
    HazardSearch search(zone.grid, 0.1, 60.0);
    std::mt19937 rng(21);
    int compared = 0;
    for (int trial = 0; trial < 300; ++trial) {
        const int r = static_cast<int>(rng() % zone.grid.rows);
        const int c = static_cast<int>(rng() % zone.grid.cols);
        const WindowPlane& plane = zone.planes.PlaneAt(r, c);
        if (!plane.valid) continue;
        std::string what;
        const double expected = HazardMargin(zone.grid, plane, r, c, 0.0, 0.1, what);
        const std::optional<long> squared =
            search.NearestSquared(SitePlane(zone.grid, plane, r, c));
        if (expected / kCellM > 60.0 + 1e-9) {
            EXPECT_FALSE(squared) << r << ", " << c;
            continue;
        }
        ASSERT_TRUE(squared) << r << ", " << c;
        EXPECT_EQ(std::sqrt(double(*squared)) * kCellM, expected) << r << ", " << c;
        ++compared;
    }
    EXPECT_GT(compared, 200);
}

}  // namespace
}  // namespace sistr::landing
