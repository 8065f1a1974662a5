// The exact Euclidean distance transform behind the site's clearance term, against brute force.
#include <gtest/gtest.h>

#include <random>

#include "hazard_clearance.hpp"

namespace sistr::landing {
namespace {

TEST(LandingHazardClearance, SquaredDistancesEqualBruteForceOnRandomMasks) {
    std::mt19937 rng(2012);
    for (int trial = 0; trial < 40; ++trial) {
        const int rows = 1 + static_cast<int>(rng() % 40), cols = 1 + static_cast<int>(rng() % 50);
        const double density = static_cast<double>(rng() % 100) / 1000.0 + 0.001;
        std::bernoulli_distribution is_hazard(density);
        std::vector<unsigned char> hazard(static_cast<std::size_t>(rows * cols));
        for (auto& h : hazard) h = is_hazard(rng);
        hazard[rng() % hazard.size()] = 1;  // at least one
        const std::vector<double> d2 = SquaredDistanceToHazard(rows, cols, hazard);
        for (int r = 0; r < rows; ++r) {
            for (int c = 0; c < cols; ++c) {
                double best = INFINITY;
                for (int rr = 0; rr < rows; ++rr)
                    for (int cc = 0; cc < cols; ++cc)
                        if (hazard[static_cast<std::size_t>(rr * cols + cc)])
                            best =
                                std::min(best, double((rr - r) * (rr - r) + (cc - c) * (cc - c)));
                ASSERT_EQ(d2[static_cast<std::size_t>(r * cols + c)], best)
                    << trial << ": " << r << ", " << c;
            }
        }
    }
}

}  // namespace
}  // namespace sistr::landing
