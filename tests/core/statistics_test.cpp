// The order statistics against the sorted sample's index, as each rule is defined (Hyndman and
// Fan 1996's type 1 for the nearest rank; the lower neighbour of their type 7 for LowerQuantile).
#include "sistr/core/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace sistr {
namespace {

TEST(Statistics, TheMedianOfAnEvenCountIsTheUpperMiddleValue) {
    EXPECT_EQ(Median({4.0, 1.0, 3.0, 2.0}), 3.0);
    EXPECT_EQ(Median({5.0, 1.0, 3.0}), 3.0);
    EXPECT_EQ(Median({7.0}), 7.0);
}

TEST(Statistics, QuantilesPickTheSortedSamplesIndexOfTheirRule) {
    std::mt19937 random(7);
    std::normal_distribution<double> normal(0.0, 1.0);
    for (std::size_t n : {1u, 2u, 19u, 20u, 101u}) {
        std::vector<double> v(n);
        for (double& x : v) x = normal(random);
        std::vector<double> sorted = v;
        std::sort(sorted.begin(), sorted.end());
        for (double q : {0.0, 0.005, 0.5, 0.95, 0.98, 1.0}) {
            const auto lower = static_cast<std::size_t>(std::floor(q * double(n - 1)));
            EXPECT_EQ(LowerQuantile(v, q), sorted[lower]) << n << " " << q;
            if (q == 0.0) continue;
            const auto rank =
                std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(q * double(n))));
            EXPECT_EQ(NearestRankPercentile(v, q), sorted[std::min(n, rank) - 1]) << n << " " << q;
        }
    }
    // Twenty values 1..20: the 95th percentile by nearest rank is the 19th.
    std::vector<double> twenty;
    for (int i = 20; i >= 1; --i) twenty.push_back(i);
    EXPECT_EQ(NearestRankPercentile(twenty, 0.95), 19.0);
    EXPECT_EQ(LowerQuantile(twenty, 0.5), 10.0);
}

}  // namespace
}  // namespace sistr
