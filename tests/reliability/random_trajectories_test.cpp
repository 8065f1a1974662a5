// 10,000 seeded random trajectories through the path the controller takes (workspace mapping
// with clipping, then sampling at the loop rate): no commanded pose outside the reach and no
// speed outside Table 1. One in fifty is also flown through the GantryController against the
// drive emulator over loopback, with the e-stop pressed at a random cycle: motion stops within
// that cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "../rig/raw_client.hpp"
#include "sistr/rig/drive_emulator_server.hpp"
#include "sistr/rig/gantry_controller.hpp"
#include "sistr/rig/rig_limits.hpp"
#include "sistr/rig/workspace_mapping.hpp"

namespace sistr::rig {
namespace {

using testing::RawClient;

constexpr int kTrajectories = 10'000;
constexpr int kFlownEvery = 50;
constexpr double kRateHz = 100.0;
// The controller writes setpoints in counts of 1 um / 1 urad.
constexpr double kQuantum = 1e-6;

// An aircraft-frame trajectory that asks for too much on purpose: per axis a centre that may lie
// outside the reach, two sinusoids whose speeds reach several times Table 1, now and then a
// jump (an infinite speed), a slow drift below the minimum speed, or no motion at all.
Trajectory RandomTrajectory(std::mt19937_64& rng, const RigLimits& limits, double& knot_dt) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const double duration = 0.3 + 2.7 * unit(rng);
    knot_dt = unit(rng) < 0.7 ? 0.01 : 0.02 + 0.05 * unit(rng);
    struct AxisMotion {
        double centre, a1, w1, p1, a2, w2, p2, drift, jump_t, jump;
    };
    std::array<AxisMotion, kAxisCount> motion{};
    for (Axis axis : kAllAxes) {
        const AxisLimits& l = limits[axis];
        const double span = l.max_position - l.min_position;
        AxisMotion& m = motion[Index(axis)];
        m.centre = l.min_position - 0.2 * span + 1.4 * span * unit(rng);
        const double style = unit(rng);
        if (style < 0.15) continue;  // this axis stands still
        m.a1 = 0.4 * span * unit(rng);
        m.w1 = 0.2 + 6.0 * unit(rng);
        m.p1 = 6.283 * unit(rng);
        m.a2 = 0.1 * span * unit(rng);
        m.w2 = 5.0 + 20.0 * unit(rng);
        m.p2 = 6.283 * unit(rng);
        if (style < 0.3) m.a1 = m.a2 = 0.0;
        m.drift = (unit(rng) - 0.5) * 2.0 * l.min_speed;  // slower than the drive can move
        if (unit(rng) < 0.2) {
            m.jump_t = duration * unit(rng);
            m.jump = (unit(rng) - 0.5) * 0.5 * span;
        }
    }
    Trajectory trajectory;
    const int knots = static_cast<int>(duration / knot_dt);
    for (int k = 0; k <= knots; ++k) {
        const double t = k * knot_dt;
        Pose pose;
        for (Axis axis : kAllAxes) {
            const AxisMotion& m = motion[Index(axis)];
            pose[axis] = m.centre + m.a1 * std::sin(m.w1 * t + m.p1) +
                         m.a2 * std::sin(m.w2 * t + m.p2) + m.drift * t +
                         (m.jump != 0.0 && t >= m.jump_t ? m.jump : 0.0);
        }
        trajectory.push_back({t, pose});
    }
    return trajectory;
}

// What the controller commands: the setpoints sampled at the loop rate from t = 0.
Trajectory Commanded(const Trajectory& setpoints) {
    Trajectory commanded;
    const auto cycles = static_cast<int>(std::floor(Duration(setpoints) * kRateHz + 1e-9));
    for (int k = 0; k <= cycles; ++k) {
        const double t = k / kRateHz;
        commanded.push_back({t, SampleAt(setpoints, t)});
    }
    return commanded;
}

// Independent of the project's checker: every pose inside the reach, every cycle's speed at
// most Table 1's maximum. Returns a description of the first breach, or "".
std::string FirstBreach(const Trajectory& commanded, const RigLimits& limits, double tolerance) {
    for (std::size_t k = 0; k < commanded.size(); ++k) {
        for (Axis axis : kAllAxes) {
            const AxisLimits& l = limits[axis];
            const double p = commanded[k].pose[axis];
            if (p < l.min_position - tolerance || p > l.max_position + tolerance) {
                return "t=" + std::to_string(commanded[k].t) + " " + std::string(AxisName(axis)) +
                       " at " + std::to_string(p) + " outside the reach";
            }
            if (k == 0) continue;
            const double dt = commanded[k].t - commanded[k - 1].t;
            const double v = std::abs(p - commanded[k - 1].pose[axis]) / dt;
            if (v > l.max_speed + 2.0 * tolerance / dt) {
                return "t=" + std::to_string(commanded[k].t) + " " + std::string(AxisName(axis)) +
                       " speed " + std::to_string(v) + " above " + std::to_string(l.max_speed);
            }
        }
    }
    return "";
}

struct Flight {
    RunOutcome outcome;
    std::vector<GantrySample> samples;
    RawClient::Status after{};
    RawClient::Status later{};
};

// Flies `setpoints` on an in-process emulator without encoder noise (so a standing axis reads
// exactly the same twice), pressing the e-stop from the operator's own connection once the
// sample of cycle `estop_cycle` has been delivered.
Flight Fly(const Trajectory& setpoints, std::size_t estop_cycle) {
    DriveEmulatorConfig config;
    config.encoder_noise_m = 0.0;
    config.encoder_noise_rad = 0.0;
    config.home = setpoints.front().pose;
    DriveEmulatorServer server(config);
    server.Start();
    RawClient panel(server.Port());
    RigEndpoint endpoint;
    endpoint.port = server.Port();
    GantryController controller(endpoint, ControllerConfig{});
    Flight flight;
    flight.outcome = controller.Run(setpoints, [&](const GantrySample& s) {
        flight.samples.push_back(s);
        if (flight.samples.size() == estop_cycle + 1) {
            panel.WriteRegister(regs::kEmergencyStop, 1);
        }
    });
    flight.after = panel.ReadStatus();
    std::this_thread::sleep_for(std::chrono::milliseconds(30));  // three cycles of nothing
    flight.later = panel.ReadStatus();
    return flight;
}

TEST(RandomTrajectories, TenThousandNeverCommandAPoseOutsideTheWorkspaceOrASpeedOutsideTable1) {
    const RigLimits limits = RigLimits::Sistr();
    std::mt19937_64 rng(8);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    int clipped = 0, flown = 0, estopped = 0, accel_at_loop_rate = 0;
    for (int n = 0; n < kTrajectories; ++n) {
        double knot_dt = 0.0;
        const Trajectory aircraft = RandomTrajectory(rng, limits, knot_dt);
        WorkspaceMapping mapping;
        mapping.scale = 0.5 + 1.5 * unit(rng);
        mapping.clip = true;
        const MappedTrajectory mapped = MapToWorkspace(aircraft, mapping, limits);
        ASSERT_TRUE(mapped.Flyable())
            << "trajectory " << n << ": clipping left " << mapped.violations.front().Describe();
        if (!mapped.violations.empty()) ++clipped;
        const Trajectory commanded = Commanded(mapped.setpoints);
        const std::string breach = FirstBreach(commanded, limits, 1e-9);
        ASSERT_EQ(breach, "") << "trajectory " << n;
        // The minimum speeds (a drive ignores slower commands) by the project's own rule: a
        // moving run below the minimum that strays more than the stiction tolerance. Table 1
        // has no accelerations; the clipper keeps its assumed ones at the trajectory's own
        // samples, which sampling at another rate can concentrate into one cycle.
        for (const LimitViolation& v : CheckTrajectory(commanded, limits)) {
            ASSERT_EQ(v.kind, LimitKind::kAcceleration)
                << "trajectory " << n << ": " << v.Describe();
            if (knot_dt == 0.01) ++accel_at_loop_rate;
        }

        if (n % kFlownEvery != 0 || commanded.size() < 12) continue;
        ++flown;
        const auto estop_cycle =
            5 + static_cast<std::size_t>(unit(rng) * static_cast<double>(commanded.size() - 10));
        const Flight flight = Fly(mapped.setpoints, estop_cycle);
        ASSERT_EQ(flight.outcome.status, RunStatus::kEmergencyStop)
            << "trajectory " << n << ": " << flight.outcome.message;
        ++estopped;
        ASSERT_EQ(flight.samples.size(), estop_cycle + 2) << "trajectory " << n;
        std::vector<TimedPose> sent;
        for (const GantrySample& s : flight.samples) sent.push_back({s.t, s.commanded});
        ASSERT_EQ(FirstBreach(sent, limits, kQuantum), "") << "trajectory " << n << " as flown";
        // Within one cycle: the encoders of the cycle after the e-stop are those of the cycle
        // it was pressed in, nothing moves, and nothing moves later either.
        const GantrySample& pressed = flight.samples[estop_cycle];
        const GantrySample& next = flight.samples[estop_cycle + 1];
        for (Axis axis : kAllAxes) {
            EXPECT_EQ(next.encoder[axis], pressed.encoder[axis]) << n << " " << AxisName(axis);
            EXPECT_EQ(RawClient::Velocity(flight.after, axis), 0.0) << n << " " << AxisName(axis);
            EXPECT_EQ(RawClient::Velocity(flight.later, axis), 0.0) << n << " " << AxisName(axis);
        }
        for (Axis axis : kAllAxes) {
            const int encoder = regs::EncoderOffset(axis);
            EXPECT_EQ(RawClient::Counts(flight.later, encoder),
                      RawClient::Counts(flight.after, encoder))
                << "trajectory " << n << ": " << AxisName(axis) << " moved after the e-stop";
        }
        EXPECT_TRUE(RawClient::At(flight.later, regs::kStatusWord) & regs::kStatusEmergencyStop);
    }
    EXPECT_EQ(accel_at_loop_rate, 0);  // sampled at its own rate, the clipper's accelerations hold
    EXPECT_GT(clipped, kTrajectories / 2);  // the generator really asked for too much
    EXPECT_EQ(estopped, flown);
    EXPECT_GE(flown, kTrajectories / kFlownEvery - 5);
    std::printf("%d trajectories, %d needed clipping, %d flown with an e-stop\n", kTrajectories,
                clipped, flown);
}

}  // namespace
}  // namespace sistr::rig
