// The order statistics against the sorted sample's index, as each rule is defined (Hyndman and
// Fan 1996's type 1 for the nearest rank; the lower neighbour of their type 7 for LowerQuantile).
#include "sistr/core/statistics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <span>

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

TEST(Statistics, TheMidpointMedianAveragesTheTwoMiddleValuesInPlace) {
    std::vector<double> values = {9.0, 4.0, 1.0, 3.0, 2.0, 8.0};
    // Two groups of one array, as the landing grid's cells: {9, 4, 1, 3} and {2, 8}.
    EXPECT_EQ(MidpointMedianInPlace(std::span<double>(values).subspan(0, 4)), 3.5);
    EXPECT_EQ(MidpointMedianInPlace(std::span<double>(values).subspan(4, 2)), 5.0);
    std::vector<double> odd = {5.0, 1.0, 3.0};
    EXPECT_EQ(MidpointMedianInPlace(odd), 3.0);
    std::vector<double> one = {7.0};
    EXPECT_EQ(MidpointMedianInPlace(one), 7.0);
}

TEST(Statistics, PearsonsCorrelationIsOneForALineAndZeroWithoutSpread) {
    EXPECT_DOUBLE_EQ(PearsonCorrelation({1.0, 2.0, 3.0, 4.0}, {3.0, 5.0, 7.0, 9.0}), 1.0);
    EXPECT_DOUBLE_EQ(PearsonCorrelation({1.0, 2.0, 3.0, 4.0}, {4.0, 3.0, 2.0, 1.0}), -1.0);
    EXPECT_EQ(PearsonCorrelation({1.0, 2.0, 3.0}, {2.0, 2.0, 2.0}), 0.0);
    // x = (1, 2, 3), y = (1, 3, 2): r = 0.5 (sxy 1, sxx 2, syy 2).
    EXPECT_DOUBLE_EQ(PearsonCorrelation({1.0, 2.0, 3.0}, {1.0, 3.0, 2.0}), 0.5);
}

}  // namespace
}  // namespace sistr
