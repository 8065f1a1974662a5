#include "sistr/experiments/planned_run.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::experiments {
namespace {

SweepPath OneLeg(double speed) {
    SweepPath path;
    path.start = Pose::FromXyzRpy(1.0, 1.0, 2.0, 0, 0, 0);
    path.acceleration_mps2 = 0.5;
    SweepStep leg;
    leg.move = {Pose::FromXyzRpy(4.0, 1.0, 2.0, 0, 0, 0), speed, 1.0};
    path.steps.push_back(leg);
    return path;
}

TEST(SweepTrajectory, CruisesAtTheWaypointSpeedAndTakesTheTrapezoidsTime) {
    const Trajectory t = BuildSweepTrajectory(OneLeg(0.35), 0.01);
    // d = 3 m, v = 0.35 m/s, a = 0.5 m/s^2: T = d/v + v/a = 8.5714 + 0.7 s, plus the 1 s hold.
    EXPECT_NEAR(t.back().t, 3.0 / 0.35 + 0.35 / 0.5 + 1.0, 1e-9);
    const double mid = (SampleAt(t, 5.01)[Axis::kX] - SampleAt(t, 5.0)[Axis::kX]) / 0.01;
    EXPECT_NEAR(mid, 0.35, 1e-9);
    EXPECT_DOUBLE_EQ(t.back().pose[Axis::kX], 4.0);
    for (std::size_t i = 1; i < t.size(); ++i) ASSERT_GT(t[i].t, t[i - 1].t);
}

Experiment SweepExperiment(const SweepPath& path) {
    Experiment e;
    e.kind = ExperimentKind::kRigSweep;
    e.sweep = path;
    return e;
}

TEST(PlanRun, ASweepInsideTheRigIsFlyable) {
    const PlannedRun run = PlanRun(SweepExperiment(OneLeg(0.35)));
    EXPECT_TRUE(run.Flyable());
    EXPECT_TRUE(run.violations.empty());
}

TEST(PlanRun, ASweepFasterThanTable1IsRefusedNamingTheAxis) {
    const PlannedRun run = PlanRun(SweepExperiment(OneLeg(0.9)));
    ASSERT_FALSE(run.Flyable());
    EXPECT_EQ(run.violations.front().axis, Axis::kX);
    EXPECT_EQ(run.violations.front().kind, rig::LimitKind::kSpeedAboveMax);
    EXPECT_NEAR(run.violations.front().limit, 0.61, 1e-12);
}

TEST(PlanRun, ClippingMakesTheSweepFlyableAndSaysWhere) {
    Experiment e = SweepExperiment(OneLeg(0.9));
    e.mapping.clip = true;
    const PlannedRun run = PlanRun(e);
    EXPECT_TRUE(run.Flyable());
    ASSERT_FALSE(run.violations.empty());
    EXPECT_TRUE(run.violations.front().clipped);
}

TEST(PlanRun, ASweepOutOfReachIsRefusedAtTheTimeItLeaves) {
    SweepPath path = OneLeg(0.3);
    path.steps[0].move.pose[Axis::kX] = 6.0;  // the enclosure ends at 5.79 m
    const PlannedRun run = PlanRun(SweepExperiment(path));
    ASSERT_FALSE(run.Flyable());
    const auto& v = run.violations.front();
    EXPECT_EQ(v.kind, rig::LimitKind::kPosition);
    EXPECT_EQ(v.axis, Axis::kX);
    // x passes 5.64 m (the reach) on the cruise at 0.3 m/s: t = ramp + (5.64 - 1 - ramp dist)/v.
    const double ramp_t = 0.3 / 0.5, ramp_d = 0.5 * 0.5 * ramp_t * ramp_t;
    EXPECT_NEAR(v.t, ramp_t + (5.64 - 1.0 - ramp_d) / 0.3, 0.011);
}

TEST(PlanRun, TheShippedFlightIsFlyableOnceClipped) {
    const Experiment e = LoadExperiment(std::filesystem::path(SISTR_SOURCE_DIR) /
                                        "experiments/examples/flight_urban.yaml");
    const PlannedRun run = PlanRun(e);
    EXPECT_TRUE(run.Flyable());
    EXPECT_FALSE(run.aircraft_track.empty());
    // 15 m up in the aircraft's frame is 0.6 + 1.5 m on the rig.
    EXPECT_NEAR(run.setpoints.front().pose[Axis::kZ], 2.1, 0.01);
}

}  // namespace
}  // namespace sistr::experiments

namespace sistr::experiments {
namespace {

TEST(SweepSteps, ScansObscurantsAndRepeatsBecomeHoldsAndATimeline) {
    const sistr::testing::TempDir dir("steps");
    const Experiment e = LoadExperiment(dir.Write("e.yaml", R"(name: steps
kind: rig_sweep
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  waypoints:
    - {scans: 10}
    - obscurant: {type: uniform, visibility_m: 15}
    - {hold_s: 2.0}
    - repeat: 2
      steps:
        - {scans: 5}
        - obscurant: {type: none}
)"));
    ASSERT_EQ(e.sweep.steps.size(), 3u + 2u * 2u);
    const PlannedRun run = PlanRun(e);
    // 180 deg at 0.5 deg: one scan per 2 mirror sweeps at 75 Hz = 26.67 ms; a scans step holds
    // for one scan more than asked.
    const double scan = 2.0 / 75.0;
    ASSERT_EQ(run.obscurants.size(), 1u + 1u + 2u);
    EXPECT_EQ(run.obscurants[0].obscurant.type, ObscurantType::kNone);
    EXPECT_NEAR(run.obscurants[1].t_s, 11 * scan, 1e-9);
    EXPECT_EQ(run.obscurants[1].obscurant.type, ObscurantType::kUniform);
    EXPECT_NEAR(run.obscurants[2].t_s, 11 * scan + 2.0 + 6 * scan, 1e-9);
    EXPECT_NEAR(Duration(run.setpoints), 11 * scan + 2.0 + 2 * 6 * scan, 1e-9);
}

TEST(SweepSteps, AStepOfNoKnownKindSaysWhatIsExpected) {
    const sistr::testing::TempDir dir("steps-bad");
    try {
        LoadExperiment(dir.Write("e.yaml",
                                 "name: s\nkind: rig_sweep\npath:\n  start: {xyz: [1, 1, 2]}\n"
                                 "  waypoints:\n    - {speed: 0.3}\n"));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("path.waypoints[0]: expected a step"),
                  std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace sistr::experiments

namespace sistr::experiments {
namespace {

constexpr const char* kFlyStep = R"(name: fly-step
kind: rig_sweep
clip: true
path:
  start: {xyz: [1.0, 1.0, 2.0]}
  waypoints:
    - {scans: 5}
    - fly:
        mode: waypoints
        start: {xyz: [0, 0, 15]}
        waypoints:
          - {xyz: [10, 0, 15], speed: 2.0, hold_s: 1.0}
      mapping: {scale: 0.1, offset: {xyz: [2.0, 2.5, 0.6]}}
      speed: 0.3
    - {xyz: [1.0, 1.0, 2.0], speed: 0.3}
)";

TEST(SweepSteps, AFlyStepApproachesTheMappedFlightThenFliesIt) {
    const sistr::testing::TempDir dir("fly-step");
    const Experiment e = LoadExperiment(dir.Write("e.yaml", kFlyStep));
    ASSERT_EQ(e.sweep.steps.size(), 3u);
    EXPECT_EQ(e.sweep.steps[1].kind, SweepStep::Kind::kFly);
    const PlannedRun run = PlanRun(e);
    EXPECT_TRUE(run.Flyable());
    // The flight's mapped start is (2.0, 2.5, 2.1); its end 1 m further in x, held there; the
    // path comes back to where it began.
    double closest_to_start = 1e9;
    bool reached_end = false;
    for (const TimedPose& p : run.setpoints) {
        const Eigen::Vector3d at = p.pose.Translation();
        closest_to_start = std::min(closest_to_start, (at - Eigen::Vector3d(2.0, 2.5, 2.1)).norm());
        reached_end |= (at - Eigen::Vector3d(3.0, 2.5, 2.1)).norm() < 0.01;
    }
    EXPECT_LT(closest_to_start, 1e-3);
    EXPECT_TRUE(reached_end);
    EXPECT_NEAR(run.setpoints.back().pose[Axis::kX], 1.0, 1e-9);
    for (std::size_t i = 1; i < run.setpoints.size(); ++i)
        ASSERT_GT(run.setpoints[i].t, run.setpoints[i - 1].t);
}

TEST(SweepSteps, AFlyStepsErrorsNameTheStepsKeyPath) {
    const sistr::testing::TempDir dir("fly-step-bad");
    std::string text = kFlyStep;
    text.replace(text.find("speed: 2.0"), 10, "speed: -2.0");
    try {
        LoadExperiment(dir.Write("e.yaml", text));
        FAIL();
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("path.waypoints[1].fly.waypoints[0].speed"),
                  std::string::npos)
            << e.what();
        EXPECT_NE(std::string(e.what()).find(":12:"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace sistr::experiments
