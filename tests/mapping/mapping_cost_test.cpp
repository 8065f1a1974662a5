// The mapper's private pieces of eq. 3 against direct computations: the factored quadratic form
// of a scan pair (ScanConsistencyCost) equals sum_i d_i^T B_i^-1 d_i up to a constant at any
// poses, for isotropic and for point-to-line B, and again after Reset to another association;
// PointInformation puts B's thin axis across a line.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "point_information.hpp"
#include "scan_consistency_cost.hpp"
#include "sistr/core/pose.hpp"

namespace sistr::mapping {
namespace {

// The downward mount of the spec's default (scan plane vertical), offset from the carriage.
const Pose kMount = Pose::FromXyzRpy(0.1, -0.05, -0.2, 0.0, std::numbers::pi / 2, 0.0);

std::vector<PointPair> RandomPairs(std::mt19937_64& rng, bool anisotropic) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<PointPair> pairs;
    for (int i = 0; i < 60; ++i) {
        // A return in the current sensor plane, expressed in the current carriage frame.
        const Eigen::Vector3d p_s(3.0 + u(rng), 2.0 * u(rng), 0.0);
        PointPair pair{kMount.Transform() * p_s, Eigen::Vector2d(3.0 + u(rng), 2.0 * u(rng)),
                       Eigen::Matrix2d::Identity() / 0.01};
        if (anisotropic) {
            const double a = std::numbers::pi * u(rng);
            const Eigen::Vector2d n(std::cos(a), std::sin(a));
            pair.information = n * n.transpose() / (0.02 * 0.02) +
                               (Eigen::Matrix2d::Identity() - n * n.transpose()) / 0.01;
        }
        pairs.push_back(pair);
    }
    return pairs;
}

// sum_i d_i^T W_i d_i with d_i the current point mapped into the previous sensor frame, minus
// its partner there: eq. 3 written out, one point at a time.
double DirectSum(const std::vector<PointPair>& pairs, const Pose& previous, const Pose& current) {
    const Eigen::Isometry3d T =
        kMount.Transform().inverse() * previous.Transform().inverse() * current.Transform();
    double sum = 0.0;
    for (const PointPair& pair : pairs) {
        const Eigen::Vector2d d = (T * pair.p_current_c).head<2>() - pair.q_previous_s;
        sum += d.dot(pair.information * d);
    }
    return sum;
}

ScanConsistencyCost CostOf(const std::vector<PointPair>& pairs) {
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_sc = kMount.Rotation().transpose();
    return ScanConsistencyCost(pairs, R_sc.data(), kMount.Translation());
}

double FactoredSum(const ScanConsistencyCost& cost, const Pose& previous, const Pose& current) {
    double r[ScanConsistencyCost::kResiduals];
    EXPECT_TRUE(cost(previous.values.data(), current.values.data(), r));
    double sum = 0.0;
    for (double v : r) sum += v * v;
    return sum;
}

// At six random pose pairs, the factored cost differs from eq. 3 written out point by point over
// `pairs` by one constant: the poses move the sum by thousands, the constant must not move.
void ExpectPointSumUpToAConstant(const ScanConsistencyCost& cost,
                                 const std::vector<PointPair>& pairs, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    double offset = NAN;
    for (int trial = 0; trial < 6; ++trial) {
        const Pose previous =
            Pose::FromXyzRpy(u(rng), u(rng), 2.0 + u(rng), 0.1 * u(rng), 0.1 * u(rng), u(rng));
        const Pose current =
            Pose::FromXyzRpy(u(rng), u(rng), 2.0 + u(rng), 0.1 * u(rng), 0.1 * u(rng), u(rng));
        const double direct = DirectSum(pairs, previous, current);
        const double difference = direct - FactoredSum(cost, previous, current);
        if (trial == 0) offset = difference;
        EXPECT_NEAR(difference, offset, 1e-6 * direct) << "trial " << trial;
    }
}

class ScanConsistencyCostB : public ::testing::TestWithParam<bool> {};

INSTANTIATE_TEST_SUITE_P(IsotropicAndPointToLine, ScanConsistencyCostB,
                         ::testing::Values(false, true));

TEST_P(ScanConsistencyCostB, EqualsThePointSumUpToAConstantAtAnyPoses) {
    std::mt19937_64 rng(5);
    const std::vector<PointPair> pairs = RandomPairs(rng, GetParam());
    ExpectPointSumUpToAConstant(CostOf(pairs), pairs, rng);
}

// The aligner keeps one cost per scan pair and refills it each alternation: after Reset the
// cost is the new association's alone (nothing of the old one left), and no pairs is no term.
TEST(ScanConsistencyCost, ResetLeavesTheNewAssociationsPointSumAndNothingOfTheOld) {
    std::mt19937_64 rng(8);
    const std::vector<PointPair> old_pairs = RandomPairs(rng, false);
    const std::vector<PointPair> new_pairs = RandomPairs(rng, true);
    ScanConsistencyCost cost = CostOf(old_pairs);
    cost.Reset(new_pairs);
    ExpectPointSumUpToAConstant(cost, new_pairs, rng);
    cost.Reset({});
    const Pose pose = Pose::FromXyzRpy(0.3, -0.2, 2.1, 0.05, -0.04, 0.7);
    EXPECT_EQ(FactoredSum(cost, pose, Pose::FromXyzRpy(0.5, 0.1, 1.9, 0.0, 0.02, 0.2)), 0.0);
}

TEST(PointInformation, IsThinAcrossALineAndIsotropicAtACornerAndOnRepeatedPoints) {
    const double sd = 0.1, sd_n = 0.02, angle = 0.4;
    const Eigen::Vector2d along(std::cos(angle), std::sin(angle)),
        across(-std::sin(angle), std::cos(angle));
    std::vector<Eigen::Vector2d> points;
    for (int k = 0; k < 9; ++k) points.push_back(Eigen::Vector2d(2.0, 1.0) + 0.03 * k * along);
    // A corner: then 5 points at a right angle to the line.
    for (int k = 1; k <= 5; ++k) points.push_back(points[8] + 0.03 * k * across);
    for (int k = 0; k < 5; ++k)
        points.push_back(Eigen::Vector2d(5.0, 5.0));  // one spot, five times

    const auto W = PointInformation(points, sd, sd_n);
    ASSERT_EQ(W.size(), points.size());
    const Eigen::Matrix2d isotropic = Eigen::Matrix2d::Identity() / (sd * sd);
    for (int j : {2, 4, 6}) {
        EXPECT_NEAR(across.dot(W[j] * across), 1.0 / (sd_n * sd_n), 1e-6) << j;
        EXPECT_NEAR(along.dot(W[j] * along), 1.0 / (sd * sd), 1e-6) << j;
        EXPECT_NEAR(across.dot(W[j] * along), 0.0, 1e-6) << j;
    }
    EXPECT_TRUE(W[8].isApprox(isotropic)) << W[8];    // the corner
    EXPECT_TRUE(W[16].isApprox(isotropic)) << W[16];  // the repeated points: no direction
    for (const Eigen::Matrix2d& w : PointInformation(points, sd, 0.0))
        EXPECT_TRUE(w.isApprox(isotropic));
}

}  // namespace
}  // namespace sistr::mapping
