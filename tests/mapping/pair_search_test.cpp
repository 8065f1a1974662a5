// The planar pair search against a motion known by construction: two scans of one room cast
// from two poses, the measured motion a quarter radian and centimetres off. The answer must be
// the constructed motion, to a few millimetres (which the coarse point-to-point stage alone does
// not reach: the refinement on the pair's score must do its part).
#include "pair_search.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "link_motion.hpp"
#include "point_information.hpp"

namespace sistr::mapping {
namespace {

struct PairSearchTestWall {
    Eigen::Vector2d a, b;
};

// A 9 x 5 m room with a pillar, in the world plane.
std::vector<PairSearchTestWall> PairSearchTestRoom() {
    const auto box = [](double x0, double y0, double x1, double y1) {
        return std::vector<PairSearchTestWall>{
            {{x0, y0}, {x1, y0}}, {{x1, y0}, {x1, y1}}, {{x1, y1}, {x0, y1}}, {{x0, y1}, {x0, y0}}};
    };
    std::vector<PairSearchTestWall> walls = box(-3.0, -1.0, 6.0, 4.0);
    for (const PairSearchTestWall& w : box(2.0, 1.5, 2.6, 2.1)) walls.push_back(w);
    return walls;
}

// 361 beams over the half plane ahead of a sensor at (x, y) facing yaw, in beam order: each
// return in the sensor frame (x ahead), 5 mm of range noise.
std::vector<Eigen::Vector2d> PairSearchTestScan(double x, double y, double yaw,
                                                std::mt19937_64& rng) {
    std::normal_distribution<double> noise(0.0, 0.005);
    std::vector<Eigen::Vector2d> points;
    for (int beam = 0; beam <= 360; ++beam) {
        const double phi = -M_PI / 2 + beam * M_PI / 360.0;
        const Eigen::Vector2d d(std::cos(yaw + phi), std::sin(yaw + phi));
        double nearest = std::numeric_limits<double>::infinity();
        for (const PairSearchTestWall& w : PairSearchTestRoom()) {
            // origin + t d = a + u (b - a), t > 0, u in [0, 1]
            const Eigen::Vector2d e = w.b - w.a, r = w.a - Eigen::Vector2d(x, y);
            const double det = d.x() * -e.y() + e.x() * d.y();
            if (std::abs(det) < 1e-12) continue;
            const double t = (r.x() * -e.y() + e.x() * r.y()) / det;
            const double u = (d.x() * r.y() - d.y() * r.x()) / det;
            if (t > 0.0 && u >= 0.0 && u <= 1.0) nearest = std::min(nearest, t);
        }
        if (!std::isfinite(nearest) || nearest > 8.0) continue;
        const double range = nearest + noise(rng);
        points.emplace_back(range * std::cos(phi), range * std::sin(phi));
    }
    return points;
}

TEST(PairSearch, RecoversTheConstructedMotionFromAQuarterRadianAndCentimetresOff) {
    std::mt19937_64 rng(11);
    const PlanarMotion truth{0.45, 0.12, 0.3};
    const std::vector<Eigen::Vector2d> previous_s = PairSearchTestScan(0.0, 0.0, 0.0, rng);
    const std::vector<Eigen::Vector2d> current_s =
        PairSearchTestScan(truth.x, truth.y, truth.yaw, rng);
    // A level mount at the carriage's origin: sensor and carriage frames are one.
    const MountGeometry mount{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
    std::vector<Eigen::Vector3d> previous_c, current_c;
    for (const Eigen::Vector2d& p : previous_s) previous_c.emplace_back(p.x(), p.y(), 0.0);
    for (const Eigen::Vector2d& p : current_s) current_c.emplace_back(p.x(), p.y(), 0.0);
    const ScanTree tree(previous_s);
    PairSearchSettings settings;
    settings.search_rad = 0.8;
    settings.point_normal_sd_m = 0.03;
    const std::vector<Eigen::Matrix2d> information =
        PointInformation(previous_s, settings.point_sd_m, settings.point_normal_sd_m);
    const PlanarMotion measured{truth.x + 0.08, truth.y - 0.06, truth.yaw - 0.25};

    const PlanarMotion found = SearchPairMotion(tree, previous_s, previous_c, information,
                                                current_c, measured, mount, settings);
    EXPECT_NEAR(found.x, truth.x, 0.003);
    EXPECT_NEAR(found.y, truth.y, 0.003);
    EXPECT_NEAR(found.yaw, truth.yaw, 0.001);
}

// A link's motion (link_motion.hpp): the first seed a whole wing's turn off (1.4 rad, beyond the
// search's +-0.8), the second (the odometry's) a tenth of a radian and centimetres off. The better
// fit wins; the far seed alone fits too few points to be kept as a link.
TEST(LinkMotion, KeepsTheSeedWhoseSearchFitsBestAndScoresTheFit) {
    std::mt19937_64 rng(12);
    const PlanarMotion truth{0.6, -0.2, 0.2};
    const std::vector<Eigen::Vector2d> a_s = PairSearchTestScan(0.0, 0.0, 0.0, rng);
    const std::vector<Eigen::Vector2d> b_s = PairSearchTestScan(truth.x, truth.y, truth.yaw, rng);
    const MountGeometry mount{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
    std::vector<Eigen::Vector3d> a_c, b_c;
    for (const Eigen::Vector2d& p : a_s) a_c.emplace_back(p.x(), p.y(), 0.0);
    for (const Eigen::Vector2d& p : b_s) b_c.emplace_back(p.x(), p.y(), 0.0);
    const ScanTree tree(a_s);
    PairSearchSettings settings;
    settings.search_rad = 0.8;
    settings.point_normal_sd_m = 0.03;
    settings.differential_sd_m = 1.0;
    settings.differential_sd_rad = 0.5;
    const std::vector<Eigen::Matrix2d> information =
        PointInformation(a_s, settings.point_sd_m, settings.point_normal_sd_m);
    const PlanarMotion turned{truth.x - 0.5, truth.y + 0.4, truth.yaw + 1.4};
    const PlanarMotion odometry{truth.x + 0.05, truth.y - 0.04, truth.yaw - 0.1};

    const LinkMotion link = SearchLinkMotion(tree, a_s, a_c, information, b_c, {turned, odometry},
                                             0.8, mount, settings);
    EXPECT_NEAR(link.motion.x, truth.x, 0.005);
    EXPECT_NEAR(link.motion.y, truth.y, 0.005);
    EXPECT_NEAR(link.motion.yaw, truth.yaw, 0.002);
    EXPECT_GT(link.fit.inlier_share, 0.9);
    const PairFit at_truth =
        ScorePairMotion(tree, a_s, a_c, information, b_c, truth, mount, settings);
    EXPECT_NEAR(link.fit.nll, at_truth.nll, 0.05 * at_truth.nll + 1.0);

    const LinkMotion far =
        SearchLinkMotion(tree, a_s, a_c, information, b_c, {turned}, 0.8, mount, settings);
    EXPECT_LT(far.fit.inlier_share, 0.6);
}

}  // namespace
}  // namespace sistr::mapping
