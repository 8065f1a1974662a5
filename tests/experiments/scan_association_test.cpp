// The mapper's bounded nearest-neighbour search and the bound it is given, against brute force
// and against the information matrices themselves: the bound may change no association.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "point_information.hpp"
#include "scan_association.hpp"

namespace sistr::experiments::mapping {
namespace {

TEST(ScanTree, NearestWithinIsTheBruteForceNearestInsideTheBoundAndNoneOutside) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-5.0, 5.0);
    std::vector<Eigen::Vector2d> points(361);
    for (auto& p : points) p = {u(rng), u(rng)};
    const ScanTree tree(points);
    int inside = 0, outside = 0, guessed_inside = 0;
    for (int q = 0; q < 2000; ++q) {
        const Eigen::Vector2d query(1.5 * u(rng), 1.5 * u(rng));
        std::size_t best = 0, second = 0;
        double best_d2 = std::numeric_limits<double>::infinity(), second_d2 = best_d2;
        for (std::size_t j = 0; j < points.size(); ++j) {
            const double d2 = (points[j] - query).squaredNorm();
            if (d2 < best_d2) {
                second = best;
                second_d2 = best_d2;
                best_d2 = d2;
                best = j;
            } else if (d2 < second_d2) {
                second = j;
                second_d2 = d2;
            }
        }
        const double bound = 0.09;  // (0.3 m)^2: about half the queries find a point inside it
        // Started from no guess, the nearest point itself, the second nearest or any point.
        for (const std::size_t guess : {ScanTree::kNone, best, second, static_cast<std::size_t>(q) % points.size()}) {
            double d2 = -1.0;
            const std::size_t j = guess == ScanTree::kNone ? tree.NearestWithin(query, bound, d2)
                                                           : tree.NearestWithin(query, bound, guess, d2);
            if (best_d2 < bound) {
                inside += guess == ScanTree::kNone;
                guessed_inside += guess == second && second_d2 < bound;
                ASSERT_EQ(j, best) << "query " << q << " guess " << guess;
                ASSERT_NEAR(d2, best_d2, 1e-12);
            } else {
                outside += guess == ScanTree::kNone;
                ASSERT_EQ(j, ScanTree::kNone) << "query " << q << " guess " << guess;
            }
        }
    }
    EXPECT_GT(inside, 200);
    EXPECT_GT(outside, 200);
    EXPECT_GT(guessed_inside, 100);  // guesses that bound the search but are not the answer
}

TEST(PointInformation, NoDirectionOfAnyBIsWiderThanLargestPointVariance) {
    std::mt19937_64 rng(11);
    std::normal_distribution<double> noise(0.0, 0.01);
    // A wall, a corner and scattered points: line-like, corner and isotropic B all occur.
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 40; ++i) points.push_back({2.0 + noise(rng), -1.0 + 0.05 * i});
    for (int i = 0; i < 40; ++i) points.push_back({2.0 - 0.05 * i, 1.0 + noise(rng)});
    std::uniform_real_distribution<double> u(-4.0, 4.0);
    for (int i = 0; i < 40; ++i) points.push_back({u(rng), u(rng)});
    for (const auto& [sd, normal_sd] : {std::pair{0.1, 0.03}, {0.02, 0.0}, {0.05, 0.2}}) {
        const auto information = PointInformation(points, sd, normal_sd);
        const double largest = LargestPointVariance(sd, normal_sd);
        double widest = 0.0;
        for (const Eigen::Matrix2d& info : information) {
            const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(info);
            widest = std::max(widest, 1.0 / eigen.eigenvalues()[0]);  // B's largest variance
        }
        EXPECT_LE(widest, largest * (1.0 + 1e-9)) << sd << " " << normal_sd;
        // And it is tight: some point has exactly that variance in some direction.
        EXPECT_GE(widest, largest * (1.0 - 1e-9)) << sd << " " << normal_sd;
    }
}

}  // namespace
}  // namespace sistr::experiments::mapping
