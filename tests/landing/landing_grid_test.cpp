// The elevation grid's gap filling (a normalised box filter, cv::boxFilter) against the mean of
// the measured cells in each empty cell's square, summed cell by cell.
#include "sistr/landing/landing_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "landing_terrain.hpp"

namespace sistr::landing {
namespace {

TEST(LandingGrid, FillsAnEmptyCellWithTheMeanOfTheMeasuredCellsInItsSquareAndNoFartherOne) {
    // Rolling ground seen through random gaps and two large holes, one at the grid's corner.
    test::TerrainSampling s;
    s.x1 = 4.0, s.y1 = 3.0;
    s.spacing_m = 0.05;
    std::mt19937 rng(9);
    std::bernoulli_distribution dropped(0.3);
    std::vector<bool> drop(100000);
    for (std::size_t i = 0; i < drop.size(); ++i) drop[i] = dropped(rng);
    s.hole = [&](double x, double y) {
        const auto i = static_cast<std::size_t>(std::lround(x / 0.05) * 97 + std::lround(y / 0.05));
        return drop[i % drop.size()] || std::hypot(x - 2.0, y - 1.5) < 0.4 ||
               std::hypot(x, y) < 0.5;
    };
    const auto z = [](double x, double y) { return 1.0 + 0.3 * std::sin(x) * std::cos(1.3 * y); };
    GridConfig config;
    config.cell_m = 0.05;
    config.fill_radius_m = 0.10;  // k = 2: squares of 5 x 5 cells
    const ElevationGrid grid = BuildElevationGrid(SampleTerrain(z, s), config);
    ASSERT_EQ(grid.rows, 61);
    ASSERT_EQ(grid.cols, 81);
    const int k = 2;
    int filled = 0, unknown = 0;
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            if (grid.measured[grid.Index(r, c)]) {
                // One point at each cell's centre: the cell holds its height.
                ASSERT_NEAR(grid.At(r, c), z(c * 0.05, r * 0.05), 1e-12) << r << ", " << c;
                continue;
            }
            double sum = 0.0;
            int n = 0;
            for (int rr = std::max(0, r - k); rr <= std::min(grid.rows - 1, r + k); ++rr) {
                for (int cc = std::max(0, c - k); cc <= std::min(grid.cols - 1, c + k); ++cc) {
                    if (!grid.measured[grid.Index(rr, cc)]) continue;
                    sum += grid.At(rr, cc);
                    ++n;
                }
            }
            if (n == 0) {
                EXPECT_FALSE(grid.Known(r, c)) << r << ", " << c;
                ++unknown;
            } else {
                EXPECT_NEAR(grid.At(r, c), sum / n, 1e-12) << r << ", " << c;
                ++filled;
            }
        }
    }
    EXPECT_GT(filled, 1000);
    EXPECT_GT(unknown, 20);
}

}  // namespace
}  // namespace sistr::landing
