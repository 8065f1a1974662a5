// The sd of the odometry's heading change over a span (odometry_heading.hpp): for a heading with
// independent noise per pose and no drift, sqrt(2) times the noise, whatever the span.
#include "odometry_heading.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace sistr::mapping {
namespace {

using Block = std::array<double, kPoseSize>;

TEST(OdometryHeading, SpanSdIsTheSpreadOfTheHeadingChangesAgainstTheSolution) {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, 0.02);
    std::vector<Block> poses(3000), measured(3000);
    for (std::size_t t = 0; t < poses.size(); ++t) {
        const double k = static_cast<double>(t);
        poses[t] = {0.1 * k, 0.0, 0.0, 0.0, 0.0, 0.01 * k};
        measured[t] = poses[t];
        measured[t][5] += 0.3 + noise(rng);  // another frame's heading, per-pose noise
    }
    for (std::size_t span : {1u, 50u, 200u})
        EXPECT_NEAR(HeadingSpanSd(poses, measured, span), std::sqrt(2.0) * 0.02, 0.002) << span;
    // A drifting odometry: the spread grows with the span.
    for (std::size_t t = 0; t < poses.size(); ++t) {
        const double k = static_cast<double>(t);
        measured[t][5] += 0.001 * std::sin(0.01 * k) * k;
    }
    EXPECT_GT(HeadingSpanSd(poses, measured, 200), 3.0 * HeadingSpanSd(poses, measured, 1));
    // Too few scans for the span: none.
    EXPECT_EQ(HeadingSpanSd(std::vector<Block>(10), std::vector<Block>(10), 10), 0.0);
}

}  // namespace
}  // namespace sistr::mapping
