#include "drive_bank.hpp"

#include <modbus.h>

#include <cmath>
#include <string>

#include "sistr/core/error.hpp"

namespace sistr::rig {
namespace {

constexpr std::uint32_t kMaxCyclePeriodUs = 1'000'000;
constexpr std::uint32_t kDefaultCyclePeriodUs = 10'000;  // 100 Hz

bool Touches(int offset, int count, int reg) { return reg >= offset && reg < offset + count; }

}  // namespace

DriveBank::DriveBank(const DriveEmulatorConfig& config, Clock::time_point now)
    : config_(config), rng_(config.seed), wall_time_(now), last_heartbeat_(now) {
    config.layout.Validate();
    if (!(config.encoder_noise_m >= 0.0) || !(config.encoder_noise_rad >= 0.0)) {
        throw Error("drive emulator: encoder noise must be >= 0 (got " +
                    std::to_string(config.encoder_noise_m) + " m, " +
                    std::to_string(config.encoder_noise_rad) + " rad)");
    }
    if (!(config.watchdog_s >= 0.0 && config.watchdog_s <= regs::kMaxWatchdogS)) {
        throw Error("drive emulator: watchdog_s must lie in [0, 65.535] s (got " +
                    std::to_string(config.watchdog_s) + ")");
    }
    for (Axis axis : kAllAxes) {
        const AxisLimits& limits = config.limits[axis];
        const double home = config.home[axis];
        if (home < limits.min_position || home > limits.max_position) {
            throw Error("drive emulator: home " + std::string(AxisName(axis)) + " = " +
                        std::to_string(home) + " " + std::string(AxisUnit(axis)) +
                        " lies outside the axis's reach [" + std::to_string(limits.min_position) +
                        ", " + std::to_string(limits.max_position) + "]");
        }
        axes_.emplace_back(limits, home, config.layout.position_unit);
        regs::PutI32(&command_[regs::SetpointOffset(axis)], config.layout.ToCounts(home));
    }
    command_[regs::kClockMode] = static_cast<std::uint16_t>(regs::ClockModeValue::kFreeRunning);
    regs::PutU32(&command_[regs::kCyclePeriodUs], kDefaultCyclePeriodUs);
    command_[regs::kWatchdogTimeoutMs] =
        static_cast<std::uint16_t>(std::lround(config.watchdog_s * 1000.0));
    ReadEncoders();
    UpdateStatus();
}

int DriveBank::CheckWrite(int offset, const std::uint16_t* values, int count) const {
    CommandImage after = command_;
    for (int i = 0; i < count; ++i) after[static_cast<std::size_t>(offset + i)] = values[i];
    const auto touches = [&](int reg) { return Touches(offset, count, reg); };
    if (touches(regs::kControlWord) && (after[regs::kControlWord] & ~regs::kControlValidBits)) {
        return MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
    }
    if (touches(regs::kClockMode) &&
        after[regs::kClockMode] > static_cast<std::uint16_t>(regs::ClockModeValue::kStepped)) {
        return MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
    }
    const std::uint32_t period_us = regs::GetU32(&after[regs::kCyclePeriodUs]);
    if ((touches(regs::kCyclePeriodUs) || touches(regs::kCyclePeriodUs + 1)) &&
        (period_us == 0 || period_us > kMaxCyclePeriodUs)) {
        return MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
    }
    if (touches(regs::kEmergencyStop) && after[regs::kEmergencyStop] > 1) {
        return MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE;
    }
    return 0;
}

void DriveBank::ApplyWrite(int offset, const std::uint16_t* values, int count,
                           Clock::time_point now) {
    Tick(now);  // the time up to this write passes under the old command
    const CommandImage before = command_;
    for (int i = 0; i < count; ++i) command_[static_cast<std::size_t>(offset + i)] = values[i];
    const auto touches = [&](int reg) { return Touches(offset, count, reg); };

    if (touches(regs::kEmergencyStop) && command_[regs::kEmergencyStop] == 1 && !estop_) {
        estop_ = true;
        enabled_ = false;
        for (AxisDynamics& axis : axes_) axis.Halt();  // stop within the cycle
        LatchFault(regs::FaultCode::kEmergencyStop, 0);
    }
    if (touches(regs::kControlWord)) {
        const std::uint16_t control = command_[regs::kControlWord];
        if ((control & regs::kControlFaultReset) && command_[regs::kEmergencyStop] == 0) {
            estop_ = false;
            watchdog_tripped_ = false;
            fault_ = regs::FaultCode::kNone;
            fault_axes_ = 0;
        }
        if (!(control & regs::kControlEnable)) {
            enabled_ = false;
        } else if (!enabled_ && fault_ == regs::FaultCode::kNone && !estop_) {
            Enable(now);
        }
    }
    if (touches(regs::kHeartbeat) && command_[regs::kHeartbeat] != before[regs::kHeartbeat]) {
        last_heartbeat_ = now;
    }
    if (touches(regs::kCycleCounter) || touches(regs::kCycleCounter + 1)) {
        const std::uint32_t counter = regs::GetU32(&command_[regs::kCycleCounter]);
        // Signed difference: a counter that restarts (a new run) or repeats rebases the
        // commanded motion instead of jumping by 2^32 periods.
        const auto steps = static_cast<std::int32_t>(counter - cycle_);
        cycle_ = counter;
        if (Stepped() && Tracking()) {
            if (steps > 0) {
                StepTracking(steps * CyclePeriodS());
            } else {
                for (Axis axis : kAllAxes) axes_[Index(axis)].Rebase(Setpoint(axis));
            }
        }
        if (Stepped()) {
            ReadEncoders();  // one encoder sample per cycle
            if (config_.on_stepped_cycle)
                config_.on_stepped_cycle(cycle_ * CyclePeriodS(), TruePose());
        }
    }
    UpdateStatus();
}

void DriveBank::Tick(Clock::time_point now) {
    const double dt = std::chrono::duration<double>(now - wall_time_).count();
    wall_time_ = now;
    const double watchdog_s = command_[regs::kWatchdogTimeoutMs] * 1e-3;
    if (Tracking() && watchdog_s > 0.0 &&
        std::chrono::duration<double>(now - last_heartbeat_).count() > watchdog_s) {
        watchdog_tripped_ = true;
        enabled_ = false;
        command_[regs::kControlWord] &= static_cast<std::uint16_t>(~regs::kControlEnable);
        LatchFault(regs::FaultCode::kWatchdog, 0);
    }
    if (Tracking()) {
        if (!Stepped()) {
            StepTracking(dt);
            ReadEncoders();
        }
    } else {
        StepStopping(dt);
    }
    UpdateStatus();
}

Pose DriveBank::TruePose() const {
    Pose pose;
    for (Axis axis : kAllAxes) pose[axis] = axes_[Index(axis)].Position();
    return pose;
}

bool DriveBank::Stepped() const {
    return command_[regs::kClockMode] == static_cast<std::uint16_t>(regs::ClockModeValue::kStepped);
}

double DriveBank::CyclePeriodS() const {
    return regs::GetU32(&command_[regs::kCyclePeriodUs]) * 1e-6;
}

void DriveBank::LatchFault(regs::FaultCode code, std::uint16_t axes) {
    if (fault_ != regs::FaultCode::kNone) return;  // the first fault is the one to report
    fault_ = code;
    fault_axes_ = axes;
}

void DriveBank::Enable(Clock::time_point now) {
    enabled_ = true;
    last_heartbeat_ = now;
    for (Axis axis : kAllAxes) axes_[Index(axis)].Rebase(Setpoint(axis));
}

void DriveBank::StepTracking(double dt) {
    std::uint16_t outside = 0;
    for (Axis axis : kAllAxes) {
        if (!axes_[Index(axis)].InReach(Setpoint(axis)))
            outside |= static_cast<std::uint16_t>(1u << Index(axis));
    }
    if (outside != 0) {
        LatchFault(regs::FaultCode::kPositionLimit, outside);
        enabled_ = false;
        StepStopping(dt);
        return;
    }
    for (Axis axis : kAllAxes) axes_[Index(axis)].Track(Setpoint(axis), dt);
}

void DriveBank::StepStopping(double dt) {
    bool moving = false;
    for (AxisDynamics& axis : axes_) {
        moving = moving || axis.Velocity() != 0.0;
        axis.ControlledStop(dt);
    }
    // A drive at rest and not tracking holds its last encoder reading, so idle time between
    // runs draws no noise and a stepped run's recording stays reproducible.
    if (moving) ReadEncoders();
}

void DriveBank::ReadEncoders() {
    for (Axis axis : kAllAxes) {
        const double sd = IsAngular(axis) ? config_.encoder_noise_rad : config_.encoder_noise_m;
        const double noise = sd * unit_normal_(rng_);
        encoders_[Index(axis)] = config_.layout.ToCounts(axes_[Index(axis)].Position() + noise);
    }
}

void DriveBank::UpdateStatus() {
    bool moving = false;
    for (const AxisDynamics& axis : axes_) moving = moving || axis.Velocity() != 0.0;
    std::uint16_t word = 0;
    if (Tracking()) word |= regs::kStatusEnabled;
    if (moving) word |= regs::kStatusMoving;
    if (fault_ != regs::FaultCode::kNone) word |= regs::kStatusFault;
    if (estop_) word |= regs::kStatusEmergencyStop;
    if (watchdog_tripped_) word |= regs::kStatusWatchdogTripped;
    const auto at = [&](int offset) { return &status_[static_cast<std::size_t>(offset)]; };
    *at(regs::kStatusWord) = word;
    *at(regs::kFaultCode) = static_cast<std::uint16_t>(fault_);
    *at(regs::kFaultAxes) = fault_axes_;
    regs::PutU32(at(regs::kCycleEcho), cycle_);
    for (Axis axis : kAllAxes) {
        regs::PutI32(at(regs::EncoderOffset(axis)), encoders_[Index(axis)]);
        regs::PutI32(at(regs::VelocityOffset(axis)),
                     config_.layout.ToCounts(axes_[Index(axis)].Velocity()));
    }
}

double DriveBank::Setpoint(Axis axis) const {
    return config_.layout.FromCounts(regs::GetI32(&command_[regs::SetpointOffset(axis)]));
}

}  // namespace sistr::rig
