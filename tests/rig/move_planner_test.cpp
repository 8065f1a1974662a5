#include "sistr/rig/move_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rig_test_support.hpp"
#include "sistr/core/error.hpp"
#include "sistr/rig/workspace_mapping.hpp"

namespace sistr::rig {
namespace {

using testing::Centre;

constexpr double kPeriod = 0.01;

Pose Moved(Axis axis, double by) {
    Pose p = Centre();
    p[axis] += by;
    return p;
}

// x 3 m, y 1 m, z 1.5 m, yaw 1.5 rad: x is the slowest and sets the duration (5.53 s); every
// other axis still cruises well above its minimum speed, with ramps longer than 0.11 s.
Pose FarTarget() { return Pose::FromXyzRpy(1.0, 2.0, 4.5, 0.0, 0.0, 1.5); }
Pose FarStart() { return Pose::FromXyzRpy(4.0, 1.0, 3.0, 0.0, 0.0, 0.0); }

TEST(PlanMove, TakesTheAnalyticTrapezoidTimeForALongSingleAxisMove) {
    // d = 3 m > v^2 / a = 0.372 m: T = d / v + v / a.
    const Trajectory plan =
        PlanMove(Centre(), Moved(Axis::kX, -2.0), RigLimits::Sistr(), 0.0, kPeriod);
    EXPECT_NEAR(plan.back().t, 2.0 / 0.61 + 0.61 / 1.0, 1e-9);
}

TEST(PlanMove, TakesTheAnalyticTriangleTimeForAShortSingleAxisMove) {
    // d = 0.2 m < v^2 / a: T = 2 sqrt(d / a).
    const Trajectory plan =
        PlanMove(Centre(), Moved(Axis::kZ, 0.2), RigLimits::Sistr(), 5.0, kPeriod);
    EXPECT_NEAR(plan.back().t - 5.0, 2.0 * std::sqrt(0.2 / 1.0), 1e-9);
}

TEST(PlanMove, StartsAndEndsExactlyOnTheGivenPoses) {
    const Trajectory plan = PlanMove(FarStart(), FarTarget(), RigLimits::Sistr(), 2.0, kPeriod);
    ASSERT_GE(plan.size(), 2u);
    EXPECT_EQ(plan.front().t, 2.0);
    EXPECT_EQ(plan.front().pose, FarStart());
    EXPECT_EQ(plan.back().pose, FarTarget());
    EXPECT_NEAR(plan[1].t - plan[0].t, kPeriod, 1e-12);
}

TEST(PlanMove, PassesTheCheckWithNoViolation) {
    const RigLimits limits = RigLimits::Sistr();
    for (const LimitViolation& v :
         CheckTrajectory(PlanMove(FarStart(), FarTarget(), limits, 0.0, kPeriod), limits)) {
        ADD_FAILURE() << v.Describe();
    }
}

// Every axis still decelerates at its own maximum in the last samples, so none arrived early:
// a distance 0.5 a tau^2 remains tau before the end.
TEST(PlanMove, BringsAllAxesToTheTargetTogether) {
    const RigLimits limits = RigLimits::Sistr();
    const Trajectory plan = PlanMove(FarStart(), FarTarget(), limits, 0.0, kPeriod);
    ASSERT_GT(plan.size(), 20u);
    const TimedPose& late = plan[plan.size() - 11];
    const double tau = plan.back().t - late.t;
    for (Axis axis : {Axis::kX, Axis::kY, Axis::kZ, Axis::kYaw}) {
        const double remaining = std::abs(FarTarget()[axis] - late.pose[axis]);
        EXPECT_NEAR(remaining, 0.5 * limits[axis].max_acceleration * tau * tau, 1e-9)
            << AxisName(axis);
    }
}

// Stretched to x's 5.53 s, a 5 cm move on y would cruise at 9 mm/s, below y's 0.019 m/s: it moves
// at 0.019 m/s instead, arriving after 0.05 / 0.019 + 0.019 / 1 = 2.65 s, and holds.
TEST(PlanMove, RaisesASlowAxisToItsMinimumSpeedAndHoldsItAfterArrival) {
    const RigLimits limits = RigLimits::Sistr();
    Pose to = Moved(Axis::kX, -2.0);
    to[Axis::kY] += 0.05;
    const Trajectory plan = PlanMove(Centre(), to, limits, 0.0, kPeriod);
    const double arrival = 0.05 / 0.019 + 0.019;
    EXPECT_LT(SampleAt(plan, arrival - 0.1)[Axis::kY], to[Axis::kY] - 1e-3);
    EXPECT_DOUBLE_EQ(SampleAt(plan, arrival + 0.02)[Axis::kY], to[Axis::kY]);
    EXPECT_DOUBLE_EQ(SampleAt(plan, 4.0)[Axis::kY], to[Axis::kY]);
    for (const LimitViolation& v : CheckTrajectory(plan, limits)) ADD_FAILURE() << v.Describe();
}

TEST(PlanMove, ReturnsOneSampleForAMoveOfZeroLength) {
    const Trajectory plan = PlanMove(Centre(), Centre(), RigLimits::Sistr(), 1.5, kPeriod);
    ASSERT_EQ(plan.size(), 1u);
    EXPECT_EQ(plan[0].t, 1.5);
    EXPECT_EQ(plan[0].pose, Centre());
}

TEST(PlanMove, RefusesATargetOutsideTheReachNamingAxisValueAndLimit) {
    Pose to = Centre();
    to[Axis::kZ] = 6.0;
    try {
        PlanMove(Centre(), to, RigLimits::Sistr(), 0.0, kPeriod);
        FAIL() << "a target above the reach was accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("z = 6.000"), std::string::npos) << message;
        EXPECT_NE(message.find("5.800"), std::string::npos) << message;
    }
}

// Sampled every 0.3 s, y's 5 cm at its minimum 0.019 m/s arrives mid-segment: that segment
// averages below the minimum over more than 1 mm, which the rig would not follow.
TEST(PlanMove, RefusesAPeriodTooCoarseToKeepASlowAxisAboveItsMinimumSpeed) {
    Pose to = Moved(Axis::kX, -2.0);
    to[Axis::kY] += 0.05;
    EXPECT_NO_THROW(PlanMove(Centre(), to, RigLimits::Sistr(), 0.0, kPeriod));
    EXPECT_THROW(PlanMove(Centre(), to, RigLimits::Sistr(), 0.0, 0.3), Error);
}

TEST(PlanMove, RefusesAPeriodThatIsNotPositive) {
    EXPECT_THROW(PlanMove(Centre(), FarTarget(), RigLimits::Sistr(), 0.0, 0.0), Error);
}

}  // namespace
}  // namespace sistr::rig
