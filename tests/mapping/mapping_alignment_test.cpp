// The scan aligner of eqs. 1-5 on synthetic planar scans of a known room, where the true poses
// are known exactly, and its refusals and warnings for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

#include "planar_walls.hpp"
#include "sistr/core/error.hpp"
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {
namespace {

// An L-shaped room with a pillar (planar_walls.hpp casts its scans).
std::vector<Segment> Room() {
    return {{{-2, -3}, {8, -3}}, {{8, -3}, {8, 2}},   {{8, 2}, {3, 2}},   {{3, 2}, {3, 6}},
            {{3, 6}, {-2, 6}},   {{-2, 6}, {-2, -3}}, {{5, -1}, {6, -1}}, {{6, -1}, {6, 0}}};
}

MappingInput Trajectory(const std::vector<Segment>& walls, int scans, double odometry_error,
                        std::vector<Eigen::Vector3d>& truth) {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> normal(0.0, 1.0);
    MappingInput input;
    input.mount = Pose::FromXyzRpy(0, 0, 0, 0, 0, 0);
    Eigen::Vector3d measured(0.0, 0.0, 0.0);
    for (int s = 0; s < scans; ++s) {
        const Eigen::Vector3d pose(0.15 * s, 0.3 * std::sin(0.2 * s), 0.05 * s);
        if (s > 0) {
            const Eigen::Vector3d step = pose - truth.back();
            measured +=
                step + Eigen::Vector3d(odometry_error * normal(rng), odometry_error * normal(rng),
                                       0.5 * odometry_error * normal(rng));
        }
        truth.push_back(pose);
        input.t.push_back(0.1 * s);
        input.measured.push_back(
            Pose::FromXyzRpy(measured.x(), measured.y(), 0, 0, 0, measured.z()));
        input.points_s.push_back(Scan(walls, pose, rng, 0.01));
    }
    return input;
}

// The motion from pose a to pose b, in a's frame.
Eigen::Isometry3d Motion(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return Pose::FromXyzRpy(a.x(), a.y(), 0, 0, 0, a.z()).Transform().inverse() *
           Pose::FromXyzRpy(b.x(), b.y(), 0, 0, 0, b.z()).Transform();
}

double YawErrorDeg(const Eigen::Isometry3d& truth, const Eigen::Isometry3d& estimate) {
    const Eigen::Matrix3d R = (truth.inverse() * estimate).linear();
    return std::abs(std::atan2(R(1, 0), R(0, 0))) * 180.0 / std::numbers::pi;
}

class MappingAlignmentB : public ::testing::TestWithParam<double> {};

// Point-to-point (B isotropic) and point-to-line (B thin across the wall, the planar default).
INSTANTIATE_TEST_SUITE_P(PointToPointAndLine, MappingAlignmentB, ::testing::Values(0.0, 0.03));

TEST_P(MappingAlignmentB, RecoversTheRelativeMotionThatOdometryGotWrong) {
    std::vector<Eigen::Vector3d> truth;
    const MappingInput input = Trajectory(Room(), 30, 0.03, truth);
    MappingConfig config = MappingConfig::PlanarOdometry();
    config.point_sd_m = 0.05;
    config.point_normal_sd_m = GetParam();
    const MappingResult result = AlignScans(input, config);
    ASSERT_EQ(result.poses.size(), truth.size());
    EXPECT_TRUE(result.converged);
    double odometry_sq = 0.0, mapped_sq = 0.0;
    for (std::size_t s = 1; s < truth.size(); ++s) {
        const Eigen::Isometry3d true_motion = Motion(truth[s - 1], truth[s]);
        const auto error = [&](const std::vector<Pose>& poses) {
            const Eigen::Isometry3d motion =
                poses[s - 1].Transform().inverse() * poses[s].Transform();
            return (true_motion.inverse() * motion).translation().squaredNorm();
        };
        odometry_sq += error(input.measured);
        mapped_sq += error(result.poses);
    }
    const double n = static_cast<double>(truth.size() - 1);
    // Odometry steps are off by ~4 cm; 361 returns with 1 cm noise pin each step to a few mm
    // (the optimum's last digits depend on the compiler: 6.5 mm with clang-14 -O1, the
    // sanitizer build, against < 6 mm with gcc 12 Release).
    EXPECT_GT(std::sqrt(odometry_sq / n), 0.03);
    EXPECT_LT(std::sqrt(mapped_sq / n), 0.008);
}

TEST(MappingAlignment, FindsATurnThatOdometryMissedByThirtyDegrees) {
    // Odometry misses 30 deg of one step's turn (a B21 in the CSAIL log misses up to 38): from
    // there, nearest neighbours pull towards a wrong alignment; the pair search starts elsewhere.
    std::vector<Eigen::Vector3d> truth;
    MappingInput input = Trajectory(Room(), 12, 0.0, truth);
    const double missed = 30.0 * std::numbers::pi / 180.0;
    for (std::size_t s = 6; s < input.measured.size(); ++s) {
        const Eigen::Vector3d yaw_origin = truth[5];
        // The odometry after step 6 turned about the pose of scan 5 by -missed.
        const Eigen::Rotation2Dd turn(-missed);
        const Eigen::Vector2d p =
            yaw_origin.head<2>() + turn * (truth[s].head<2>() - yaw_origin.head<2>());
        input.measured[s] = Pose::FromXyzRpy(p.x(), p.y(), 0, 0, 0, truth[s].z() - missed);
    }
    const auto step_error = [&](const MappingConfig& config) {
        const MappingResult result = AlignScans(input, config);
        return YawErrorDeg(Motion(truth[5], truth[6]),
                           result.poses[5].Transform().inverse() * result.poses[6].Transform());
    };
    MappingConfig searched = MappingConfig::PlanarOdometry();
    MappingConfig local = searched;
    local.pair_search_rad = 0.0;
    EXPECT_LT(step_error(searched), 0.5);
    EXPECT_GT(step_error(local),
              5.0);  // the test can tell: without the search the turn stays wrong
}

TEST(MappingAlignment, KeepsTheFirstPoseWithoutAPrior) {
    std::vector<Eigen::Vector3d> truth;
    const MappingInput input = Trajectory(Room(), 5, 0.02, truth);
    const MappingResult result = AlignScans(input, MappingConfig::PlanarOdometry());
    EXPECT_EQ(result.poses.front(), input.measured.front());
}

TEST(MappingAlignment, RefusesScansThatAreAllNoReturn) {
    MappingInput input;
    for (int s = 0; s < 4; ++s) {
        input.t.push_back(s);
        input.measured.push_back(Pose{});
        input.points_s.emplace_back();
    }
    try {
        AlignScans(input, MappingConfig::Rotorcraft());
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("none of the 4 scans has 5 or more returns"),
                  std::string::npos)
            << e.what();
    }
}

TEST(MappingAlignment, RefusesANaNPoseNamingTheScanAndAxis) {
    std::vector<Eigen::Vector3d> truth;
    MappingInput input = Trajectory(Room(), 4, 0.0, truth);
    input.measured[2].values[1] = std::nan("");
    try {
        AlignScans(input, MappingConfig::PlanarOdometry());
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("scan 2 (t = 0.2 s): measured pose y is nan"),
                  std::string::npos)
            << e.what();
    }
}

TEST(MappingAlignment, WarnsOfAFeaturelessCorridorAndStaysFinite) {
    // Two long parallel walls: nothing fixes motion along the corridor but the odometry.
    const std::vector<Segment> corridor = {{{-50, -1.5}, {50, -1.5}}, {{-50, 1.5}, {50, 1.5}}};
    std::vector<Eigen::Vector3d> truth;
    MappingInput input = Trajectory(corridor, 10, 0.02, truth);
    const MappingResult result = AlignScans(input, MappingConfig::PlanarOdometry());
    ASSERT_FALSE(result.warnings.empty());
    EXPECT_NE(result.warnings.front().find("featureless"), std::string::npos)
        << result.warnings.front();
    for (const Pose& pose : result.poses) {
        for (double v : pose.values) EXPECT_TRUE(std::isfinite(v));
    }
}

TEST(MappingAlignment, WarnsOfScansWithoutReturnsAndOfTimeGaps) {
    std::vector<Eigen::Vector3d> truth;
    MappingInput input = Trajectory(Room(), 12, 0.0, truth);
    input.points_s[4].clear();
    for (std::size_t s = 8; s < input.t.size(); ++s) input.t[s] += 5.0;  // a 5 s hole before scan 8
    const MappingResult result = AlignScans(input, MappingConfig::PlanarOdometry());
    std::string all;
    for (const std::string& w : result.warnings) all += w + "\n";
    EXPECT_NE(all.find("1 of 12 scans have fewer than 5 returns"), std::string::npos) << all;
    EXPECT_NE(all.find("scans 4-4"), std::string::npos) << all;
    EXPECT_NE(all.find("1 gaps between scans"), std::string::npos) << all;
}

TEST(MappingAlignment, WorldPointsPlaceAReturnThroughPoseAndMount) {
    MappingInput input;
    input.t = {0.0};
    input.measured = {Pose::FromXyzRpy(1.0, 2.0, 2.0, 0, 0, std::numbers::pi / 2)};
    input.mount = Pose::FromXyzRpy(0, 0, 0, 0, std::numbers::pi / 2, 0);  // downward (spec default)
    input.points_s = {{Eigen::Vector2d(1.5, 0.0)}};                       // the middle beam, 1.5 m
    const auto points = WorldPoints(input, input.measured);
    ASSERT_EQ(points.size(), 1u);
    EXPECT_NEAR((points[0] - Eigen::Vector3d(1.0, 2.0, 0.5)).norm(), 0.0, 1e-12);
}

}  // namespace
}  // namespace sistr::mapping
