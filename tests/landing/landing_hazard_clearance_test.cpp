// The exact Euclidean distance transform behind the site's clearance and margin bound
// (cv::distanceTransform, DIST_MASK_PRECISE), against brute force, with beyond the grid's edge a
// hazard as well.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hazard_clearance.hpp"

namespace sistr::landing {
namespace {

// Nearest hazard cell or first cell beyond the edge, by trying every one.
double BruteForceDistance(int rows, int cols, const std::vector<unsigned char>& hazard, int r,
                          int c) {
    double best = std::min({r + 1.0, c + 1.0, double(rows - r), double(cols - c)});
    for (int rr = 0; rr < rows; ++rr)
        for (int cc = 0; cc < cols; ++cc)
            if (hazard[static_cast<std::size_t>(rr * cols + cc)])
                best = std::min(best, std::sqrt(double((rr - r) * (rr - r) + (cc - c) * (cc - c))));
    return best;
}

TEST(LandingHazardClearance, DistancesEqualBruteForceOnRandomMasksWithTheEdgeAHazard) {
    std::mt19937 rng(2012);
    for (int trial = 0; trial < 60; ++trial) {
        const int rows = 1 + static_cast<int>(rng() % 60), cols = 1 + static_cast<int>(rng() % 70);
        // From empty masks (the edge alone) to dense ones.
        const double density = trial < 5 ? 0.0 : static_cast<double>(rng() % 100) / 1000.0;
        std::bernoulli_distribution is_hazard(density);
        std::vector<unsigned char> hazard(static_cast<std::size_t>(rows * cols));
        for (auto& h : hazard) h = is_hazard(rng);
        const std::vector<double> d = DistanceToHazardCells(rows, cols, hazard);
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < cols; ++c) {
                // Exactly: both are the double sqrt of the same integer.
                ASSERT_EQ(d[static_cast<std::size_t>(r * cols + c)],
                          BruteForceDistance(rows, cols, hazard, r, c))
                    << trial << ": " << r << ", " << c;
            }
        }
    }
}

TEST(LandingHazardClearance, ALoneHazardInALargeGridIsExactAtEveryDistance) {
    // Distances up to about 1400 cells: the float transform's squared distances come back exact.
    const int n = 1024;
    std::vector<unsigned char> hazard(static_cast<std::size_t>(n) * n, 0);
    hazard[0] = 1;
    const std::vector<double> d = DistanceToHazardCells(n, n, hazard);
    for (int r = 0; r < n; r += 37) {
        for (int c = 0; c < n; c += 41) {
            const double edge = std::min({r + 1.0, c + 1.0, double(n - r), double(n - c)});
            ASSERT_EQ(d[static_cast<std::size_t>(r) * n + c],
                      std::min(std::sqrt(double(r) * r + double(c) * c), edge))
                << r << ", " << c;
        }
    }
}

}  // namespace
}  // namespace sistr::landing
