// The controller against the drive emulator running in another process, over loopback TCP.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include "controller_trajectories.hpp"
#include "emulator_process.hpp"
#include "raw_client.hpp"
#include "sistr/rig/gantry_controller.hpp"

namespace sistr::rig {
namespace {

using testing::EmulatorProcess;
using testing::RawClient;
using testing::Swing;
using Clock = std::chrono::steady_clock;

std::vector<GantrySample> Record(GantryController& controller, const Trajectory& setpoints,
                                 RunOutcome* outcome) {
    std::vector<GantrySample> samples;
    *outcome = controller.Run(setpoints, [&](const GantrySample& s) { samples.push_back(s); });
    return samples;
}

TEST(ControllerWithEmulator, TracksATwoSecondTrajectoryWithinLimitsToFiveEncoderSd) {
    EmulatorProcess emulator;
    GantryController controller(emulator.Endpoint(), ControllerConfig{});
    const Trajectory setpoints = Swing(2.0);
    RunOutcome outcome;
    const std::vector<GantrySample> samples = Record(controller, setpoints, &outcome);
    ASSERT_EQ(outcome.status, RunStatus::kCompleted) << outcome.message;
    ASSERT_EQ(samples.size(), 201u);
    ASSERT_EQ(outcome.cycles, 201u);
    double sum_sq = 0.0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
        EXPECT_DOUBLE_EQ(samples[k].t, static_cast<double>(k) / 100.0);
        for (Axis axis : kAllAxes) {
            // The setpoint sent is the trajectory's, to the register's 1 um / 1 urad.
            EXPECT_NEAR(samples[k].commanded[axis], setpoints[k].pose[axis], 0.5e-6);
            const double error = samples[k].encoder[axis] - samples[k].commanded[axis];
            EXPECT_LT(std::abs(error), 0.005) << "t=" << samples[k].t << " " << AxisName(axis);
            if (axis == Axis::kX) sum_sq += error * error;
        }
    }
    // No lag: the x error is the encoder noise alone (sd 1 mm; 201 samples: +-15 % at 3 sigma).
    EXPECT_NEAR(std::sqrt(sum_sq / static_cast<double>(samples.size())), 0.001, 0.00025);
}

TEST(ControllerWithEmulator, WallAndAcceleratedClocksGiveIdenticalRecordings) {
    const Trajectory setpoints = Swing(0.5);
    const auto record = [&](ClockMode clock, std::uint64_t seed) {
        EmulatorProcess emulator(seed);
        ControllerConfig config;
        config.clock = clock;
        GantryController controller(emulator.Endpoint(), config);
        RunOutcome outcome;
        auto samples = Record(controller, setpoints, &outcome);
        EXPECT_EQ(outcome.status, RunStatus::kCompleted) << outcome.message;
        return samples;
    };
    const auto start = Clock::now();
    const std::vector<GantrySample> wall = record(ClockMode::kWall, 7);
    const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
    const std::vector<GantrySample> accelerated = record(ClockMode::kAccelerated, 7);
    ASSERT_EQ(wall.size(), 51u);
    ASSERT_EQ(accelerated.size(), wall.size());
    EXPECT_GE(wall_s, 0.5);  // the wall clock really paced the 51 cycles
    for (std::size_t k = 0; k < wall.size(); ++k) {
        EXPECT_EQ(wall[k].t, accelerated[k].t);
        EXPECT_EQ(wall[k].commanded, accelerated[k].commanded) << "k=" << k;
        EXPECT_EQ(wall[k].encoder, accelerated[k].encoder) << "k=" << k;
    }
    // The comparison can tell recordings apart: another seed gives other encoder noise.
    const std::vector<GantrySample> other_seed = record(ClockMode::kAccelerated, 8);
    ASSERT_EQ(other_seed.size(), wall.size());
    EXPECT_NE(other_seed[10].encoder, wall[10].encoder);
}

TEST(ControllerWithEmulator, EmergencyStopRegisterStopsMotionWithinOneCycleAndEndsTheRun) {
    EmulatorProcess emulator;
    RawClient operator_panel(emulator.Port());
    GantryController controller(emulator.Endpoint(), ControllerConfig{});
    std::vector<GantrySample> samples;
    const RunOutcome outcome = controller.Run(Swing(2.0), [&](const GantrySample& s) {
        samples.push_back(s);
        if (samples.size() == 21) operator_panel.WriteRegister(regs::kEmergencyStop, 1);
    });
    EXPECT_EQ(outcome.status, RunStatus::kEmergencyStop) << outcome.message;
    EXPECT_EQ(outcome.cycles, 22u);  // the cycle after the e-stop reported it
    EXPECT_NE(outcome.message.find("emergency stop"), std::string::npos) << outcome.message;
    const RawClient::Status status = operator_panel.ReadStatus();
    EXPECT_TRUE(RawClient::At(status, regs::kStatusWord) & regs::kStatusEmergencyStop);
    for (Axis axis : kAllAxes) EXPECT_EQ(RawClient::Velocity(status, axis), 0.0) << AxisName(axis);
    // At t = 0.2 s x moves at 0.4 sin(0.4) = 0.16 m/s; it no longer does. Two noisy readings
    // of a standing axis differ by less than 5 sd x sqrt(2).
    EXPECT_LT(std::abs(samples[21].encoder[Axis::kX] - samples[20].encoder[Axis::kX]), 0.0071);
    EXPECT_GT(samples[21].commanded[Axis::kX] - samples[20].commanded[Axis::kX], 0.0015);
}

TEST(ControllerWithEmulator, AnEmergencyStopRequestAssertsTheDrivesEStopAndEndsTheRunAsAnEStop) {
    EmulatorProcess emulator;
    GantryController controller(emulator.Endpoint(), ControllerConfig{});
    std::atomic<bool> estop{false};
    std::size_t delivered = 0;
    const RunOutcome outcome = controller.Run(
        Swing(2.0), [&](const GantrySample&) { estop.store(++delivered == 30); }, nullptr, &estop);
    EXPECT_EQ(outcome.status, RunStatus::kEmergencyStop) << outcome.message;
    EXPECT_EQ(outcome.cycles, 30u);  // asserted before the 31st cycle's exchange
    EXPECT_NE(outcome.message.find("asserted on request"), std::string::npos) << outcome.message;
    EXPECT_NE(outcome.message.find("reports it"), std::string::npos) << outcome.message;
    // The drives saw the e-stop register itself, not only a disable: latched e-stop fault, every
    // axis standing.
    const RawClient::Status status = RawClient(emulator.Port()).ReadStatus();
    EXPECT_TRUE(RawClient::At(status, regs::kStatusWord) & regs::kStatusEmergencyStop);
    EXPECT_EQ(RawClient::At(status, regs::kFaultCode),
              static_cast<std::uint16_t>(regs::FaultCode::kEmergencyStop));
    for (Axis axis : kAllAxes) EXPECT_EQ(RawClient::Velocity(status, axis), 0.0) << AxisName(axis);
}

TEST(ControllerWithEmulator, AStopRequestEndsTheRunAtTheNextCycleWithTheDrivesDisabled) {
    EmulatorProcess emulator;
    GantryController controller(emulator.Endpoint(), ControllerConfig{});
    std::atomic<bool> stop{false};
    std::size_t delivered = 0;
    const RunOutcome outcome = controller.Run(
        Swing(2.0), [&](const GantrySample&) { stop.store(++delivered == 10); }, &stop);
    EXPECT_EQ(outcome.status, RunStatus::kInterrupted) << outcome.message;
    EXPECT_EQ(outcome.cycles, 10u);
    const RawClient::Status status = RawClient(emulator.Port()).ReadStatus();
    EXPECT_FALSE(RawClient::At(status, regs::kStatusWord) & regs::kStatusEnabled);
    EXPECT_EQ(RawClient::At(status, regs::kFaultCode), 0);
}

TEST(ControllerWithEmulator, ASetpointOutsideTheReachIsADriveFaultNamingTheAxis) {
    EmulatorProcess emulator;
    GantryController controller(emulator.Endpoint(), ControllerConfig{});
    Pose beyond = DriveEmulatorConfig{}.home;
    beyond[Axis::kY] = 6.0;  // y reaches to 5.34 m
    const RunOutcome outcome =
        controller.Run({{0.0, beyond}, {0.5, beyond}}, [](const GantrySample&) {});
    EXPECT_EQ(outcome.status, RunStatus::kDriveFault);
    EXPECT_NE(outcome.message.find("position limit' on axis y"), std::string::npos)
        << outcome.message;
    EXPECT_EQ(outcome.cycles, 2u);  // cycle 0 re-bases, cycle 1 steps into the limit
}

TEST(ControllerWithEmulator, WatchdogStopsTheRigWhenTheClientProcessIsKilled) {
    EmulatorProcess emulator;
    int moving[2];
    ASSERT_EQ(pipe(moving), 0);
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {  // the client: plays a long trajectory on the wall clock until killed
        close(moving[0]);
        ControllerConfig config;
        config.clock = ClockMode::kWall;
        GantryController controller(emulator.Endpoint(), config);
        Trajectory ramp;
        const Pose home = DriveEmulatorConfig{}.home;
        for (int k = 0; k <= 3000; ++k) {
            Pose pose = home;
            pose[Axis::kX] += 0.1 * k / 100.0;  // 0.1 m/s for 30 s
            ramp.push_back({k / 100.0, pose});
        }
        std::size_t cycles = 0;
        controller.Run(ramp, [&](const GantrySample&) {
            if (++cycles == 40) {
                const char byte = 1;
                [[maybe_unused]] auto n = write(moving[1], &byte, 1);
            }
        });
        _exit(0);
    }
    close(moving[1]);
    char byte = 0;
    ASSERT_EQ(read(moving[0], &byte, 1), 1);  // the rig is moving under the child's heartbeat
    close(moving[0]);
    kill(child, SIGKILL);
    const auto killed = Clock::now();
    waitpid(child, nullptr, 0);

    RawClient observer(emulator.Port());
    const double first_speed = RawClient::Velocity(observer.ReadStatus(), Axis::kX);
    double tripped_s = -1.0, stopped_s = -1.0;
    RawClient::Status status{};
    while (Clock::now() - killed < std::chrono::seconds(2)) {
        status = observer.ReadStatus();
        const double since_kill = std::chrono::duration<double>(Clock::now() - killed).count();
        if (tripped_s < 0.0 && RawClient::At(status, regs::kFaultCode) ==
                                   static_cast<std::uint16_t>(regs::FaultCode::kWatchdog)) {
            tripped_s = since_kill;
        }
        bool still = true;
        for (Axis axis : kAllAxes) still = still && RawClient::Velocity(status, axis) == 0.0;
        if (tripped_s >= 0.0 && still) {
            stopped_s = since_kill;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // polling, not syncing
    }
    EXPECT_NEAR(first_speed, 0.1, 0.02);  // it was moving when the client died
    // 200 ms default timeout after the last heartbeat (at most one 10 ms cycle before the kill).
    EXPECT_GE(tripped_s, 0.18);
    EXPECT_LE(tripped_s, 0.30);
    // Controlled stop from 0.1 m/s at 1 m/s^2: 0.1 s more.
    ASSERT_GE(stopped_s, 0.0) << "the rig never stopped";
    EXPECT_LE(stopped_s, tripped_s + 0.1 + 0.05);
    EXPECT_TRUE(RawClient::At(status, regs::kStatusWord) & regs::kStatusWatchdogTripped);
    EXPECT_FALSE(RawClient::At(status, regs::kStatusWord) & regs::kStatusEnabled);
}

}  // namespace
}  // namespace sistr::rig
