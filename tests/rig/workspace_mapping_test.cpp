#include "sistr/rig/workspace_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "rig_test_support.hpp"
#include "sistr/core/error.hpp"

namespace sistr::rig {
namespace {

using testing::Centre;
using testing::Sampled;

WorkspaceMapping Identity(bool clip = false) { return {1.0, Pose{}, clip}; }

TEST(WorkspaceMapping, ScalesTranslationsByTheFactorAndAddsTheOffset) {
    const Trajectory aircraft = {{0.0, Pose::FromXyzRpy(10.0, -20.0, 30.0, 0, 0, 0)},
                                 {1.0, Pose::FromXyzRpy(12.0, -18.0, 29.0, 0, 0, 0)}};
    const WorkspaceMapping mapping{0.1, Pose::FromXyzRpy(2.9, 2.7, 1.0, 0, 0, 0), false};
    const MappedTrajectory mapped = MapToWorkspace(aircraft, mapping, RigLimits::Sistr());
    ASSERT_EQ(mapped.setpoints.size(), 2u);
    EXPECT_NEAR(mapped.setpoints[0].pose[Axis::kX], 3.9, 1e-12);
    EXPECT_NEAR(mapped.setpoints[0].pose[Axis::kY], 0.7, 1e-12);
    EXPECT_NEAR(mapped.setpoints[0].pose[Axis::kZ], 4.0, 1e-12);
    EXPECT_NEAR(mapped.setpoints[1].pose[Axis::kX], 4.1, 1e-12);
    EXPECT_NEAR(mapped.setpoints[1].pose[Axis::kY], 0.9, 1e-12);
    EXPECT_NEAR(mapped.setpoints[1].pose[Axis::kZ], 3.9, 1e-12);
    EXPECT_DOUBLE_EQ(mapped.setpoints[1].t, 1.0);
    EXPECT_TRUE(mapped.violations.empty());
    EXPECT_TRUE(mapped.Flyable());
}

TEST(WorkspaceMapping, LeavesAnglesUnscaledAndAddsTheOffsetAngles) {
    const Trajectory aircraft = {{0.0, Pose::FromXyzRpy(0, 0, 0, 0.10, -0.20, 0.30)}};
    const WorkspaceMapping mapping{0.1, Pose::FromXyzRpy(3, 3, 3, 0.0, 0.05, -0.50), false};
    const Pose world = MapToWorkspace(aircraft, mapping, RigLimits::Sistr()).setpoints[0].pose;
    EXPECT_NEAR(world[Axis::kRoll], 0.10, 1e-12);
    EXPECT_NEAR(world[Axis::kPitch], -0.15, 1e-12);
    EXPECT_NEAR(world[Axis::kYaw], -0.20, 1e-12);
}

// The aircraft climbs at 5 m/s from 50.03 m; at scale 0.1 the carriage climbs at 0.5 m/s from
// 5.003 m and passes the z reach (5.80 m) at t = 1.594 s: the first sample beyond is t = 1.60 s,
// the worst the last, z = 6.003 m at t = 2 s.
TEST(WorkspaceMapping, ReportsASampleOutsideTheReachWithItsTimeAxisValueAndLimit) {
    const Trajectory aircraft = Sampled(
        2.0, 100.0, [](double t) { return Pose::FromXyzRpy(0, 0, 50.03 + 5.0 * t, 0, 0, 0); });
    const WorkspaceMapping mapping{0.1, Pose::FromXyzRpy(3, 3, 0, 0, 0, 0), false};
    const MappedTrajectory mapped = MapToWorkspace(aircraft, mapping, RigLimits::Sistr());
    ASSERT_EQ(mapped.violations.size(), 1u);
    const LimitViolation& v = mapped.violations[0];
    EXPECT_EQ(v.kind, LimitKind::kPosition);
    EXPECT_EQ(v.axis, Axis::kZ);
    EXPECT_NEAR(v.t, 1.60, 1e-9);
    EXPECT_NEAR(v.value, 6.003, 1e-9);
    EXPECT_NEAR(v.limit, 5.80, 1e-12);
    EXPECT_FALSE(v.clipped);
    EXPECT_FALSE(mapped.Flyable());
}

TEST(WorkspaceMapping, ClipsOnlyWhenAskedAndThenMarksEveryViolationClipped) {
    const Trajectory world = Sampled(
        2.0, 100.0, [](double t) { return Pose::FromXyzRpy(3, 3, 5.003 + 0.5 * t, 0, 0, 0); });
    const MappedTrajectory refused = MapToWorkspace(world, Identity(false), RigLimits::Sistr());
    EXPECT_FALSE(refused.Flyable());
    EXPECT_DOUBLE_EQ(refused.setpoints.back().pose[Axis::kZ], world.back().pose[Axis::kZ]);

    const MappedTrajectory clipped = MapToWorkspace(world, Identity(true), RigLimits::Sistr());
    ASSERT_EQ(clipped.violations.size(), 1u);
    EXPECT_TRUE(clipped.violations[0].clipped);
    EXPECT_TRUE(clipped.Flyable());
    EXPECT_LE(clipped.setpoints.back().pose[Axis::kZ], 5.80);
}

TEST(WorkspaceMapping, ThrowsOnAScaleThatIsNotPositive) {
    const Trajectory aircraft = {{0.0, Centre()}};
    for (double scale : {0.0, -0.1, std::nan("")}) {
        const WorkspaceMapping mapping{scale, Pose{}, false};
        try {
            MapToWorkspace(aircraft, mapping, RigLimits::Sistr());
            ADD_FAILURE() << "scale " << scale << " was accepted";
        } catch (const Error& e) {
            EXPECT_NE(std::string(e.what()).find("scale"), std::string::npos) << e.what();
        }
    }
}

TEST(WorkspaceMapping, ThrowsNamingTheSampleWhoseTimeDoesNotIncrease) {
    const Trajectory aircraft = {{0.0, Centre()}, {0.01, Centre()}, {0.01, Centre()}};
    try {
        MapToWorkspace(aircraft, Identity(), RigLimits::Sistr());
        FAIL() << "a repeated time was accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("sample 2"), std::string::npos) << message;
        EXPECT_NE(message.find("t=0.01"), std::string::npos) << message;
    }
}

TEST(WorkspaceMapping, ThrowsNamingTheSampleAndAxisOfANonFinitePose) {
    Trajectory aircraft = {{0.0, Centre()}, {0.01, Centre()}};
    aircraft[1].pose[Axis::kPitch] = std::nan("");
    try {
        MapToWorkspace(aircraft, Identity(), RigLimits::Sistr());
        FAIL() << "a NaN pitch was accepted";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("sample 1"), std::string::npos) << message;
        EXPECT_NE(message.find("pitch"), std::string::npos) << message;
    }
}

TEST(LimitViolation, DescribesTimeAxisValueAndLimitWithUnits) {
    EXPECT_EQ(
        (LimitViolation{3.2, Axis::kZ, LimitKind::kSpeedAboveMax, 0.75, 0.61, true}).Describe(),
        "t=3.20 s axis z: speed 0.750 m/s above the maximum 0.610 m/s (clipped)");
    EXPECT_EQ((LimitViolation{1.0, Axis::kZ, LimitKind::kPosition, 6.2, 5.8, false}).Describe(),
              "t=1.00 s axis z: position 6.200 m above the reach 5.800 m");
    EXPECT_EQ((LimitViolation{1.0, Axis::kY, LimitKind::kPosition, 0.1, 0.15, false}).Describe(),
              "t=1.00 s axis y: position 0.100 m below the reach 0.150 m");
    EXPECT_EQ(
        (LimitViolation{0.5, Axis::kX, LimitKind::kSpeedBelowMin, 0.005, 0.012, false}).Describe(),
        "t=0.50 s axis x: moves at 0.005 m/s, below the minimum speed 0.012 m/s "
        "(Table 1); the rig would not follow");
    EXPECT_EQ((LimitViolation{2.0, Axis::kYaw, LimitKind::kSpeedAboveMax, std::numbers::pi / 2,
                              std::numbers::pi / 3, false})
                  .Describe(),
              "t=2.00 s axis yaw: speed 1.571 rad/s (90.0 deg/s) above the maximum 1.047 rad/s "
              "(60.0 deg/s)");
}

// Clipping: a trajectory breaking every rule on several axes.
Trajectory EverythingWrong() {
    return Sampled(12.0, 100.0, [](double t) {
        Pose p = Centre();
        p[Axis::kX] =
            3.0 + 3.0 * std::sin(2.0 * std::numbers::pi * t / 10.0);  // out of reach, 1.9 m/s
        p[Axis::kY] = 3.0 + 0.005 * std::clamp(t - 1.0, 0.0, 3.0);    // 15 mm creep
        p[Axis::kZ] = t < 2.0 ? 3.0 : 4.0;                            // a 1 m step
        p[Axis::kYaw] = 0.5 * t;                                      // past 170 deg at 5.9 s
        return p;
    });
}

TEST(WorkspaceMapping, ClippingLeavesATrajectoryTheCheckAcceptsWithinEveryLimit) {
    const RigLimits limits = RigLimits::Sistr();
    const Trajectory world = EverythingWrong();
    const MappedTrajectory mapped = MapToWorkspace(world, Identity(true), limits);
    ASSERT_FALSE(mapped.violations.empty());
    for (const LimitViolation& v : mapped.violations) EXPECT_TRUE(v.clipped) << v.Describe();
    EXPECT_TRUE(mapped.Flyable());
    for (const LimitViolation& v : CheckTrajectory(mapped.setpoints, limits)) {
        ADD_FAILURE() << "left after clipping: " << v.Describe();
    }
    // Independently of the check: the same times, every sample in reach, every step within the
    // maximum speed.
    ASSERT_EQ(mapped.setpoints.size(), world.size());
    for (std::size_t i = 0; i < world.size(); ++i) {
        EXPECT_EQ(mapped.setpoints[i].t, world[i].t);
        for (Axis axis : kAllAxes) {
            const double p = mapped.setpoints[i].pose[axis];
            EXPECT_GE(p, limits[axis].min_position) << AxisName(axis) << " at " << world[i].t;
            EXPECT_LE(p, limits[axis].max_position) << AxisName(axis) << " at " << world[i].t;
            if (i == 0) continue;
            const double step = std::abs(p - mapped.setpoints[i - 1].pose[axis]);
            EXPECT_LE(step, limits[axis].max_speed * 0.01 + 1e-12) << AxisName(axis);
        }
    }
    // The clipped setpoint lags the step on z, then rejoins it: at 1 m/s^2 and 0.61 m/s the
    // rest-to-rest move of 1 m takes 1/0.61 + 0.61 = 2.25 s.
    EXPECT_LT(SampleAt(mapped.setpoints, 3.0)[Axis::kZ], 3.9);
    EXPECT_NEAR(SampleAt(mapped.setpoints, 6.0)[Axis::kZ], 4.0, 1e-9);
}

TEST(WorkspaceMapping, ClippingLeavesAFlyableTrajectoryUnchanged) {
    const Trajectory world = Sampled(4.0, 100.0, [](double t) {
        Pose p = Centre();
        p[Axis::kX] = 3.0 + 0.5 * std::sin(t);
        p[Axis::kRoll] = 0.2 * std::sin(t);
        return p;
    });
    const MappedTrajectory mapped = MapToWorkspace(world, Identity(true), RigLimits::Sistr());
    EXPECT_TRUE(mapped.violations.empty());
    EXPECT_EQ(mapped.setpoints.size(), world.size());
    for (std::size_t i = 0; i < world.size(); ++i)
        EXPECT_EQ(mapped.setpoints[i].pose, world[i].pose);
}

// A drive ignoring speeds below its minimum holds, then moves at the minimum speed: for a creep
// of 10 mm at 5 mm/s from t = 1 s to 3 s on x (minimum 0.012 m/s), it leaves at
// 3 - 0.010 / 0.012 = 2.167 s and is back on the setpoint once the 0.012 m/s is reached.
TEST(WorkspaceMapping, ClippingReplacesACreepByAHoldThenAMoveAtTheMinimumSpeed) {
    const Trajectory world = Sampled(5.0, 100.0, [](double t) {
        Pose p = Centre();
        p[Axis::kX] = 3.0 + 0.005 * std::clamp(t - 1.0, 0.0, 2.0);
        return p;
    });
    const MappedTrajectory mapped = MapToWorkspace(world, Identity(true), RigLimits::Sistr());
    ASSERT_EQ(mapped.violations.size(), 1u);
    EXPECT_EQ(mapped.violations[0].kind, LimitKind::kSpeedBelowMin);
    EXPECT_TRUE(CheckTrajectory(mapped.setpoints, RigLimits::Sistr()).empty());
    EXPECT_DOUBLE_EQ(SampleAt(mapped.setpoints, 2.15)[Axis::kX], 3.0);
    EXPECT_NEAR(SampleAt(mapped.setpoints, 2.60)[Axis::kX],
                3.0 + 0.012 * (2.60 - 3.0 + 0.010 / 0.012), 1e-4);
    EXPECT_NEAR(SampleAt(mapped.setpoints, 3.5)[Axis::kX], 3.010, 1e-9);
}

}  // namespace
}  // namespace sistr::rig
