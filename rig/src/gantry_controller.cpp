#include "sistr/rig/gantry_controller.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "modbus_link.hpp"
#include "sistr/core/error.hpp"
#include "sistr/rig/register_map.hpp"

namespace sistr::rig {
namespace {

constexpr double kMaxRateHz = 10'000.0;

using CyclicBlock = std::array<std::uint16_t, regs::kCyclicCount>;
using StatusBlock = std::array<std::uint16_t, regs::kStatusCount>;

// A Modbus exception is the rig parsing a request and refusing it: with the controller's own
// requests fixed, the likeliest cause is a register map that is not the rig's.
std::string Refusal(const LinkError& error, const RegisterLayout& layout) {
    if (!error.IsModbusException()) return error.Describe();
    char map[128];
    std::snprintf(map, sizeof(map), "command_base %d, status_base %d, position_unit_m %g",
                  layout.command_base, layout.status_base, layout.position_unit);
    return error.Describe() +
           ": check rig.register_map against the rig's documented map (this controller uses " +
           map + ")";
}

// "1e-06 m"
std::string FormatUnit(double unit) {
    char text[32];
    std::snprintf(text, sizeof(text), "%g m", unit);
    return text;
}

std::string ConnectFailure(const ModbusLink& link, const LinkError& error) {
    return "cannot connect to the rig at " + link.Where() + ": " + error.Describe() +
           " (is the emulator/rig running? check rig.host/rig.port)";
}

// "cycle 51 (t=0.510 s)"
std::string WhereInRun(std::size_t cycle, double t) {
    char text[64];
    std::snprintf(text, sizeof(text), "cycle %zu (t=%.3f s)", cycle, t);
    return text;
}

std::uint16_t StatusAt(const StatusBlock& status, int offset) {
    return status[static_cast<std::size_t>(offset)];
}

Pose EncoderPose(const StatusBlock& status, const RegisterLayout& layout) {
    Pose pose;
    for (Axis axis : kAllAxes) {
        pose[axis] = layout.FromCounts(
            regs::GetI32(&status[static_cast<std::size_t>(regs::EncoderOffset(axis))]));
    }
    return pose;
}

std::string AxisList(std::uint16_t mask) {
    std::string names;
    for (Axis axis : kAllAxes) {
        if (!(mask & (1u << Index(axis)))) continue;
        names += names.empty() ? "" : ", ";
        names += AxisName(axis);
    }
    return names;
}

// Disabling brings the drives to a controlled stop; a link that fails here has nothing more
// to lose, so the caller reports the outcome it already has.
void Disable(ModbusLink& link, const RegisterLayout& layout) {
    const std::array<std::uint16_t, 1> control = {0};
    [[maybe_unused]] const auto failure =
        link.Write(layout.CommandAddress(regs::kControlWord), control);
}

// The e-stop asked for by the caller (the operator's console): asserted in the command block,
// then the status read back to say whether the rig confirms it. Either way the run ends as an
// e-stop: the drives are also disabled, so a rig that ignores the register still stops.
RunOutcome AssertEmergencyStop(ModbusLink& link, const RegisterLayout& layout, std::size_t k,
                               double t, std::size_t cycles) {
    RunOutcome outcome;
    outcome.cycles = cycles;
    const std::array<std::uint16_t, 1> asserted = {1};
    if (auto failure = link.Write(layout.CommandAddress(regs::kEmergencyStop), asserted)) {
        Disable(link, layout);
        outcome.status = RunStatus::kConnectionLost;
        outcome.message = "the e-stop asked for before " + WhereInRun(k, t) +
                          " could not be written to the rig at " + link.Where() + ": " +
                          Refusal(*failure, layout) + "; use the rig's own e-stop";
        return outcome;
    }
    StatusBlock status{};
    const bool confirmed = !link.Read(layout.status_base, status) &&
                           (StatusAt(status, regs::kStatusWord) & regs::kStatusEmergencyStop) != 0;
    Disable(link, layout);
    outcome.status = RunStatus::kEmergencyStop;
    outcome.message =
        "emergency stop asserted on request before " + WhereInRun(k, t) + " (the rig at " +
        link.Where() +
        (confirmed ? " reports it" : " does not report it; the drives were disabled") +
        "): release the e-stop (command register 0x0005 = 0) and reset the drive "
        "faults before the next run";
    return outcome;
}

}  // namespace

GantryController::GantryController(RigEndpoint endpoint, ControllerConfig config)
    : endpoint_(std::move(endpoint)), config_(config) {
    endpoint_.layout.Validate();
    if (!(config_.rate_hz > 0.0 && config_.rate_hz <= kMaxRateHz)) {
        throw Error("gantry controller: rate_hz must lie in (0, 10000] (got " +
                    std::to_string(config_.rate_hz) + ")");
    }
    if (!(config_.watchdog_s >= 2.0 / config_.rate_hz &&
          config_.watchdog_s <= regs::kMaxWatchdogS)) {
        throw Error("gantry controller: watchdog_s must lie in [2 periods, 65.535] s (got " +
                    std::to_string(config_.watchdog_s) + " at " + std::to_string(config_.rate_hz) +
                    " Hz)");
    }
}

Pose GantryController::ReadEncoders() {
    ModbusLink link(endpoint_);
    if (auto failure = link.Connect()) throw Error(ConnectFailure(link, *failure));
    StatusBlock status{};
    if (auto failure = link.Read(endpoint_.layout.status_base, status)) {
        throw Error("cannot read the encoders of the rig at " + link.Where() + ": " +
                    Refusal(*failure, endpoint_.layout));
    }
    return EncoderPose(status, endpoint_.layout);
}

RunOutcome GantryController::Run(const Trajectory& setpoints,
                                 const std::function<void(const GantrySample&)>& on_sample,
                                 const std::atomic<bool>* stop_requested,
                                 const std::atomic<bool>* estop_requested) {
    if (setpoints.empty()) throw Error("gantry controller: the setpoint trajectory is empty");
    const RegisterLayout& layout = endpoint_.layout;
    ModbusLink link(endpoint_);
    RunOutcome outcome;
    if (auto failure = link.Connect()) {
        outcome.status = RunStatus::kConnectionFailed;
        outcome.message = ConnectFailure(link, *failure);
        return outcome;
    }

    std::array<std::uint16_t, regs::kConfigCount> configuration{};
    configuration[regs::kControlWord - regs::kConfigOffset] =
        regs::kControlEnable | regs::kControlFaultReset;
    configuration[regs::kClockMode - regs::kConfigOffset] =
        static_cast<std::uint16_t>(config_.stepped_drives ? regs::ClockModeValue::kStepped
                                                          : regs::ClockModeValue::kFreeRunning);
    regs::PutU32(&configuration[regs::kCyclePeriodUs - regs::kConfigOffset],
                 static_cast<std::uint32_t>(std::lround(1e6 / config_.rate_hz)));
    configuration[regs::kWatchdogTimeoutMs - regs::kConfigOffset] =
        static_cast<std::uint16_t>(std::lround(config_.watchdog_s * 1000.0));
    if (auto failure = link.Write(layout.CommandAddress(regs::kConfigOffset), configuration)) {
        outcome.status = RunStatus::kConnectionLost;
        outcome.message = "the rig at " + link.Where() +
                          " refused the drive configuration: " + Refusal(*failure, layout);
        return outcome;
    }

    const auto last_cycle =
        static_cast<std::size_t>(std::floor(setpoints.back().t * config_.rate_hz + 1e-9));
    const auto period = std::chrono::duration<double>(1.0 / config_.rate_hz);
    const auto start = std::chrono::steady_clock::now();
    const int cyclic_address = layout.CommandAddress(regs::kCyclicOffset);
    CyclicBlock command{};
    StatusBlock status{};
    for (std::size_t k = 0; k <= last_cycle; ++k) {
        const double t = static_cast<double>(k) / config_.rate_hz;
        if (estop_requested != nullptr && estop_requested->load())
            return AssertEmergencyStop(link, layout, k, t, outcome.cycles);
        if (stop_requested != nullptr && stop_requested->load()) {
            Disable(link, layout);
            outcome.status = RunStatus::kInterrupted;
            outcome.message = "stopped on request before " + WhereInRun(k, t) +
                              "; the drives were brought to a controlled stop";
            return outcome;
        }
        const Pose wanted = SampleAt(setpoints, t);
        GantrySample sample;
        sample.t = t;
        command[regs::kHeartbeat - regs::kCyclicOffset] = static_cast<std::uint16_t>(k & 0xFFFFu);
        regs::PutU32(&command[regs::kCycleCounter - regs::kCyclicOffset],
                     static_cast<std::uint32_t>(k));
        for (Axis axis : kAllAxes) {
            const std::int32_t counts = layout.ToCounts(wanted[axis]);
            regs::PutI32(&command[regs::SetpointOffset(axis) - regs::kCyclicOffset], counts);
            sample.commanded[axis] = layout.FromCounts(counts);  // what the drives were sent
        }
        if (auto failure = link.WriteAndRead(cyclic_address, command, layout.status_base, status)) {
            outcome.status = RunStatus::kConnectionLost;
            outcome.message = (failure->IsModbusException()
                                   ? "the rig at " + link.Where() + " refused the exchange at "
                                   : "lost the link to the rig at " + link.Where() + " at ") +
                              WhereInRun(k, t) + ": " + Refusal(*failure, layout) + "; " +
                              std::to_string(outcome.cycles) + " samples were recorded before it";
            return outcome;
        }
        sample.encoder = EncoderPose(status, layout);
        try {
            on_sample(sample);
        } catch (const Error& e) {
            // Whatever keeps the samples failed (disk full, file-size limit): a rig must not
            // move unrecorded, so stop it as for an interruption and say why.
            Disable(link, layout);
            outcome.status = RunStatus::kRecordingFailed;
            outcome.message = "recording failed at " + WhereInRun(k, t) + ": " + e.what() +
                              "; the drives were brought to a controlled stop; " +
                              std::to_string(outcome.cycles) + " samples were recorded before it";
            return outcome;
        }
        ++outcome.cycles;

        const std::uint16_t word = StatusAt(status, regs::kStatusWord);
        if (word & regs::kStatusEmergencyStop) {
            Disable(link, layout);
            outcome.status = RunStatus::kEmergencyStop;
            outcome.message = "the rig at " + link.Where() + " reports its emergency stop at " +
                              WhereInRun(k, t) +
                              ": release the e-stop and reset the drive faults before the next run";
            return outcome;
        }
        if (word & regs::kStatusFault) {
            Disable(link, layout);
            const std::uint16_t code = StatusAt(status, regs::kFaultCode);
            const std::uint16_t axes = StatusAt(status, regs::kFaultAxes);
            outcome.status = RunStatus::kDriveFault;
            outcome.message = "drive fault '" + std::string(regs::FaultCodeName(code)) + "'" +
                              (axes != 0 ? " on axis " + AxisList(axes) : std::string()) + " at " +
                              WhereInRun(k, t) + " (rig at " + link.Where() + ")";
            if (code == static_cast<std::uint16_t>(regs::FaultCode::kPositionLimit)) {
                // Setpoints inside the reach that fault are counts of the wrong size.
                outcome.message +=
                    "; if the setpoints lie inside the rig's reach, check "
                    "rig.register_map.position_unit_m (this controller sends " +
                    FormatUnit(layout.position_unit) + " per count)";
            }
            return outcome;
        }
        if (!(word & regs::kStatusEnabled) || regs::GetU32(&status[regs::kCycleEcho]) != k) {
            Disable(link, layout);
            outcome.status = RunStatus::kDriveFault;
            outcome.message = "the drives of the rig at " + link.Where() +
                              " are not following this controller at " + WhereInRun(k, t) +
                              " (disabled, or another client is commanding them)";
            return outcome;
        }
        if (config_.clock == ClockMode::kWall) {
            std::this_thread::sleep_until(
                start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            period * static_cast<double>(k + 1)));
        }
    }
    Disable(link, layout);
    outcome.message = "completed " + std::to_string(outcome.cycles) + " cycles";
    return outcome;
}

std::string_view RunStatusName(RunStatus status) {
    switch (status) {
        case RunStatus::kCompleted:
            return "completed";
        case RunStatus::kConnectionFailed:
            return "connection_failed";
        case RunStatus::kConnectionLost:
            return "connection_lost";
        case RunStatus::kEmergencyStop:
            return "emergency_stop";
        case RunStatus::kDriveFault:
            return "drive_fault";
        case RunStatus::kInterrupted:
            return "interrupted";
        case RunStatus::kRecordingFailed:
            return "recording_failed";
    }
    return "unknown";
}

}  // namespace sistr::rig
