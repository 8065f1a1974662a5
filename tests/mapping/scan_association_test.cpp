// The mapper's bounded nearest-neighbour search and the bound it is given, against brute force
// and against the information matrices themselves: the bound may change no association.
#include "scan_association.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <vector>

#include "point_information.hpp"

namespace sistr::mapping {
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
        for (const std::size_t guess :
             {ScanTree::kNone, best, second, static_cast<std::size_t>(q) % points.size()}) {
            double d2 = -1.0;
            const std::size_t j = guess == ScanTree::kNone
                                      ? tree.NearestWithin(query, bound, d2)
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

// A 180-degree scan of a room with two pillars (occlusions: range jumps between neighbours) and
// dropped beams, queried from its own points moved and from anywhere around: the walk along the
// scan that a guess starts must give what brute force gives.
TEST(ScanTree, NearestWithinAlongAScanInBeamOrderIsTheBruteForceNearest) {
    std::mt19937_64 rng(19);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto range_at = [](double bearing) {
        const Eigen::Vector2d u(std::cos(bearing), std::sin(bearing));
        double range = 1e9;
        if (u.x() > 1e-12) range = std::min(range, 6.0 / u.x());
        if (std::abs(u.y()) > 1e-12) range = std::min(range, 4.0 / std::abs(u.y()));
        const std::pair<Eigen::Vector2d, double> pillars[] = {{{3.0, 1.0}, 0.3},
                                                              {{2.0, -2.0}, 0.2}};
        for (const auto& [centre, radius] : pillars) {
            const double along = centre.dot(u), miss2 = centre.squaredNorm() - along * along;
            if (along > 0.0 && miss2 < radius * radius) {
                range = std::min(range, along - std::sqrt(radius * radius - miss2));
            }
        }
        return range;
    };
    std::vector<Eigen::Vector2d> points;
    for (int b = 0; b <= 360; ++b) {
        const double bearing =
            (b - 180) * 0.5 * M_PI / 180.0;  // -90 to +90 degrees: exactly half a turn
        if (b != 0 && b != 360 && unit(rng) < 0.1) continue;  // no return
        points.push_back((range_at(bearing) + noise(rng)) *
                         Eigen::Vector2d(std::cos(bearing), std::sin(bearing)));
    }
    const ScanTree tree(points);
    ASSERT_TRUE(tree.InBeamOrder());

    std::vector<Eigen::Vector2d> queries;
    for (const auto& [dx, dy, dyaw] :
         {std::tuple{0.05, -0.02, 0.01}, {0.4, 0.3, -0.1}, {-0.8, 0.5, 0.3}}) {
        const Eigen::Rotation2Dd R(dyaw);
        for (const auto& p : points) queries.push_back(R * p + Eigen::Vector2d(dx, dy));
    }
    std::uniform_real_distribution<double> x(-1.0, 7.0), y(-5.0, 5.0);
    for (int q = 0; q < 1000; ++q) queries.push_back({x(rng), y(rng)});

    const double bound = 0.25;  // (0.5 m)^2
    int walked = 0, walked_to_another = 0;
    for (std::size_t q = 0; q < queries.size(); ++q) {
        const Eigen::Vector2d& query = queries[q];
        std::size_t best = 0;
        double best_d2 = std::numeric_limits<double>::infinity();
        for (std::size_t j = 0; j < points.size(); ++j) {
            const double d2 = (points[j] - query).squaredNorm();
            if (d2 < best_d2) {
                best_d2 = d2;
                best = j;
            }
        }
        const std::size_t n = points.size();
        for (const std::size_t guess :
             {best, (best + 1) % n, (best + n - 3) % n, (best + 8) % n, (q * 37) % n}) {
            const double guess_d2 = (points[guess] - query).squaredNorm();
            const bool walks = guess_d2 < bound && guess_d2 < 0.25 * query.squaredNorm();
            walked += walks;
            walked_to_another += walks && guess != best;
            double d2 = -1.0;
            const std::size_t j = tree.NearestWithin(query, bound, guess, d2);
            if (best_d2 < bound) {
                ASSERT_EQ(j, best) << "query " << q << " guess " << guess;
                ASSERT_NEAR(d2, best_d2, 1e-12);
            } else {
                ASSERT_EQ(j, ScanTree::kNone) << "query " << q << " guess " << guess;
            }
        }
    }
    EXPECT_GT(walked, 2000);
    EXPECT_GT(walked_to_another, 1000);  // walks that had to move off their guess

    // Shuffled, the same points are not in beam order, and the tree answers alone.
    std::vector<Eigen::Vector2d> shuffled = points;
    std::shuffle(shuffled.begin(), shuffled.end(), rng);
    EXPECT_FALSE(ScanTree(shuffled).InBeamOrder());
    // Nor are they when they span more than half a turn.
    std::vector<Eigen::Vector2d> wide = points;
    wide.push_back(Eigen::Vector2d(-1.0, 0.1) * 3.0);
    const auto bearing = [](const Eigen::Vector2d& p) { return std::atan2(p.y(), p.x()); };
    std::sort(wide.begin(), wide.end(),
              [&](const auto& a, const auto& b) { return bearing(a) < bearing(b); });
    EXPECT_FALSE(ScanTree(wide).InBeamOrder());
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
}  // namespace sistr::mapping
