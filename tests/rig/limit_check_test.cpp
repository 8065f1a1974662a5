// CheckTrajectory's rules: reach, Table 1 speeds, acceleration, slow creep, and grouping.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rig_test_support.hpp"
#include "sistr/rig/workspace_mapping.hpp"

namespace sistr::rig {
namespace {

using testing::Centre;
using testing::Distance;
using testing::Sampled;

// Holds at the centre, then moves `axis` at `speed` for `duration_s` from t = 1 s, then holds.
Trajectory ConstantSpeed(Axis axis, double speed, double duration_s, double rate_hz = 100.0) {
    return Sampled(duration_s + 2.0, rate_hz, [=](double t) {
        Pose p = Centre();
        p[axis] += speed * std::clamp(t - 1.0, 0.0, duration_s);
        return p;
    });
}

TEST(RigLimits, CarriesTheSeedPapersTable1Speeds) {
    const RigLimits limits = RigLimits::Sistr();
    EXPECT_DOUBLE_EQ(limits[Axis::kX].min_speed, 0.012);
    EXPECT_DOUBLE_EQ(limits[Axis::kY].min_speed, 0.019);
    EXPECT_DOUBLE_EQ(limits[Axis::kZ].min_speed, 0.021);
    for (Axis axis : {Axis::kX, Axis::kY, Axis::kZ}) {
        EXPECT_DOUBLE_EQ(limits[axis].max_speed, 0.61) << AxisName(axis);
    }
}

TEST(CheckTrajectory, ReportsASpeedAboveTheMaximumOnceWithItsSpeed) {
    const auto violations =
        CheckTrajectory(ConstantSpeed(Axis::kX, 0.75, 1.0, 1.0), RigLimits::Sistr());
    ASSERT_EQ(violations.size(), 1u);
    EXPECT_EQ(violations[0].kind, LimitKind::kSpeedAboveMax);
    EXPECT_EQ(violations[0].axis, Axis::kX);
    EXPECT_NEAR(violations[0].t, 1.0, 1e-12);
    EXPECT_NEAR(violations[0].value, 0.75, 1e-9);
    EXPECT_DOUBLE_EQ(violations[0].limit, 0.61);
}

// Table 1 at 1 % either side of each translational axis's minimum and maximum, sampled at
// 1 Hz so that the step from rest stays within 1 m/s^2.
TEST(CheckTrajectory, AcceptsSpeedsInsideTable1AndReportsThoseJustOutsideOnEachAxis) {
    const RigLimits limits = RigLimits::Sistr();
    for (Axis axis : {Axis::kX, Axis::kY, Axis::kZ}) {
        const double v_min = limits[axis].min_speed;
        const double v_max = limits[axis].max_speed;
        EXPECT_TRUE(CheckTrajectory(ConstantSpeed(axis, 1.01 * v_min, 2.0, 1.0), limits).empty())
            << AxisName(axis);
        EXPECT_TRUE(CheckTrajectory(ConstantSpeed(axis, 0.99 * v_max, 2.0, 1.0), limits).empty())
            << AxisName(axis);
        const auto slow = CheckTrajectory(ConstantSpeed(axis, 0.99 * v_min, 2.0, 1.0), limits);
        ASSERT_EQ(slow.size(), 1u) << AxisName(axis);
        EXPECT_EQ(slow[0].kind, LimitKind::kSpeedBelowMin);
        EXPECT_NEAR(slow[0].value, 0.99 * v_min, 1e-12);
        const auto fast = CheckTrajectory(ConstantSpeed(axis, 1.01 * v_max, 2.0, 1.0), limits);
        ASSERT_EQ(fast.size(), 1u) << AxisName(axis);
        EXPECT_EQ(fast[0].kind, LimitKind::kSpeedAboveMax);
    }
}

TEST(CheckTrajectory, ReportsAFiveMillimetrePerSecondCreepOnXAsBelowTheMinimumSpeed) {
    const auto violations =
        CheckTrajectory(ConstantSpeed(Axis::kX, 0.005, 2.0), RigLimits::Sistr());
    ASSERT_EQ(violations.size(), 1u);
    EXPECT_EQ(violations[0].kind, LimitKind::kSpeedBelowMin);
    EXPECT_EQ(violations[0].axis, Axis::kX);
    EXPECT_NEAR(violations[0].t, 1.0, 1e-9);
    EXPECT_NEAR(violations[0].value, 0.005, 1e-9);
    EXPECT_DOUBLE_EQ(violations[0].limit, 0.012);
}

TEST(CheckTrajectory, IgnoresACreepThatStaysWithinTheStictionTolerance) {
    // 0.005 m/s for 0.15 s: 0.75 mm, less than the 1 mm tolerance.
    EXPECT_TRUE(CheckTrajectory(ConstantSpeed(Axis::kX, 0.005, 0.15), RigLimits::Sistr()).empty());
}

// Rest, +0.5 m/s, through zero at the full 1 m/s^2 to -0.5 m/s, rest: sampled at 100 Hz and at
// 30 Hz (phase changes between samples), on the axis with the highest minimum speed (z).
TEST(CheckTrajectory, DoesNotReportTheRampThroughZeroSpeedOfATrapezoid) {
    const std::vector<std::pair<double, double>> phases = {{0.5, 0.0},  {0.5, 1.0}, {1.0, 0.0},
                                                           {1.0, -1.0}, {1.0, 0.0}, {0.5, 1.0}};
    for (double rate_hz : {100.0, 30.0}) {
        const Trajectory trapezoid = Sampled(5.0, rate_hz, [&](double t) {
            Pose p = Centre();
            p[Axis::kZ] += Distance(phases, t);
            return p;
        });
        for (const LimitViolation& v : CheckTrajectory(trapezoid, RigLimits::Sistr())) {
            ADD_FAILURE() << rate_hz << " Hz: " << v.Describe();
        }
    }
}

TEST(CheckTrajectory, ReportsAnInstantaneousSpeedJumpAsAnAcceleration) {
    // 0 to 0.5 m/s between two 10 ms segments: 0.5 / 0.01 = 50 m/s^2, at the sample t = 1 s.
    const auto violations = CheckTrajectory(ConstantSpeed(Axis::kY, 0.5, 1.0), RigLimits::Sistr());
    ASSERT_EQ(violations.size(), 2u);
    for (const LimitViolation& v : violations) {
        EXPECT_EQ(v.kind, LimitKind::kAcceleration);
        EXPECT_NEAR(v.value, 50.0, 1e-6);
        EXPECT_DOUBLE_EQ(v.limit, 1.0);
    }
    EXPECT_NEAR(violations[0].t, 1.0, 1e-9);
    EXPECT_NEAR(violations[1].t, 2.0, 1e-9);
}

TEST(CheckTrajectory, JudgesASpeedChangeBetweenWaypointsOverTheirMeanSegmentDuration) {
    // Waypoints 1 s apart: 0 to 0.5 m/s over 1 s is 0.5 m/s^2, flyable.
    EXPECT_TRUE(
        CheckTrajectory(ConstantSpeed(Axis::kX, 0.5, 2.0, 1.0), RigLimits::Sistr()).empty());
    // Waypoints 0.5 s apart: 0 to 0.6 m/s over 0.5 s is 1.2 m/s^2.
    const auto violations =
        CheckTrajectory(ConstantSpeed(Axis::kX, 0.6, 2.0, 2.0), RigLimits::Sistr());
    ASSERT_EQ(violations.size(), 2u);
    EXPECT_EQ(violations[0].kind, LimitKind::kAcceleration);
    EXPECT_NEAR(violations[0].value, 1.2, 1e-9);
}

// z = 5.7 + 0.2 sin(2 pi t / 3): above the 5.80 m reach for t in (0.25, 1.25) s, at most
// 0.42 m/s and 0.88 m/s^2, so the excursion is the only thing wrong.
Trajectory Excursions(double duration_s) {
    return Sampled(duration_s, 100.0, [](double t) {
        Pose p = Centre();
        p[Axis::kZ] = 5.7 + 0.2 * std::sin(2.0 * std::numbers::pi * t / 3.0);
        return p;
    });
}

TEST(CheckTrajectory, GroupsAOneSecondExcursionAtOneHundredHertzIntoOneViolation) {
    const auto violations = CheckTrajectory(Excursions(2.0), RigLimits::Sistr());
    ASSERT_EQ(violations.size(), 1u);
    EXPECT_EQ(violations[0].kind, LimitKind::kPosition);
    EXPECT_EQ(violations[0].axis, Axis::kZ);
    EXPECT_NEAR(violations[0].t, 0.25, 0.0101);
    EXPECT_NEAR(violations[0].value, 5.9, 1e-9);
    EXPECT_DOUBLE_EQ(violations[0].limit, 5.80);
}

TEST(CheckTrajectory, KeepsTwoSeparateExcursionsAsTwoViolations) {
    const auto violations = CheckTrajectory(Excursions(5.0), RigLimits::Sistr());
    ASSERT_EQ(violations.size(), 2u);
    EXPECT_NEAR(violations[0].t, 0.25, 0.0101);
    EXPECT_NEAR(violations[1].t, 3.25, 0.0101);
}

}  // namespace
}  // namespace sistr::rig
