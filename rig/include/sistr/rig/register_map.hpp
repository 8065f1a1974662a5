#pragma once
// The Modbus register map of the gantry's six axis drives, shared by the emulator
// (DriveEmulatorServer) and the controller (GantryController); docs/register-map.md is the
// table for people. Everything is a HOLDING register (Modbus Application Protocol v1.1b3,
// section 6.3 "Read Holding Registers"), so that one function 23 transaction (section 6.17
// "Read/Write Multiple registers") writes the cyclic command and reads the status back.
//
// Two blocks, a command block and a status block. Where each block starts and how many metres
// (or radians) one count is are a rig's configuration (RegisterLayout; the default is the SISTR
// map); the registers' offsets within each block and their bit meanings are fixed (regs::).
//
// Scaling: positions are int32 counts of RegisterLayout::position_unit (default 1e-6: micrometres
// for x, y, z, microradians for roll, pitch, yaw), velocities int32 counts per second, both two
// registers with the high word first (libmodbus MODBUS_GET_INT32_FROM_INT16 order). Unsigned
// 32-bit values likewise.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "sistr/core/axis.hpp"

namespace sistr::rig {
namespace regs {

// --- Command block (read/write): offsets from RegisterLayout::command_base ------------------
inline constexpr int kControlWord = 0x0000;        // bits below
inline constexpr int kClockMode = 0x0001;          // ClockModeValue
inline constexpr int kCyclePeriodUs = 0x0002;      // u32, 2 registers, 1..1'000'000 us
inline constexpr int kWatchdogTimeoutMs = 0x0004;  // 0 disables the watchdog
inline constexpr double kMaxWatchdogS = 65.535;    // the longest timeout it holds (u16 ms)
inline constexpr int kEmergencyStop = 0x0005;      // 1 asserted, 0 released
inline constexpr int kHeartbeat = 0x0006;          // any change counts as a heartbeat
inline constexpr int kCycleCounter = 0x0007;       // u32, 2 registers
inline constexpr int kSetpoints = 0x0009;          // 6 x int32 counts, axis order x..yaw
inline constexpr int kCommandCount = 0x0015;       // registers in the command block

// The configuration part a client writes once (control word to watchdog; e-stop excluded so
// that a client configuring the rig never releases an e-stop asserted by someone else).
inline constexpr int kConfigOffset = kControlWord;
inline constexpr int kConfigCount = kEmergencyStop - kControlWord;
// The cyclic part a client writes every cycle: heartbeat, cycle counter, six setpoints.
inline constexpr int kCyclicOffset = kHeartbeat;
inline constexpr int kCyclicCount = kCommandCount - kHeartbeat;

// Control word bits.
inline constexpr std::uint16_t kControlEnable = 1u << 0;      // level: drives enabled
inline constexpr std::uint16_t kControlFaultReset = 1u << 1;  // each write with it set resets
inline constexpr std::uint16_t kControlValidBits = kControlEnable | kControlFaultReset;

enum class ClockModeValue : std::uint16_t {
    kFreeRunning = 0,  // the drives advance on the emulator's wall time
    kStepped = 1,      // the drives advance by (counter change) x cycle period
};

// --- Status block (read-only): offsets from RegisterLayout::status_base ---------------------
inline constexpr int kStatusWord = 0x0000;   // bits below
inline constexpr int kFaultCode = 0x0001;    // FaultCode
inline constexpr int kFaultAxes = 0x0002;    // bit i set: axis i (x..yaw) caused the fault
inline constexpr int kCycleEcho = 0x0003;    // u32: cycle counter of the last step
inline constexpr int kEncoders = 0x0005;     // 6 x int32 counts
inline constexpr int kVelocities = 0x0011;   // 6 x int32 counts/s (true, noise-free)
inline constexpr int kStatusCount = 0x001D;  // registers in the status block

// Status word bits.
inline constexpr std::uint16_t kStatusEnabled = 1u << 0;
inline constexpr std::uint16_t kStatusMoving = 1u << 1;
inline constexpr std::uint16_t kStatusFault = 1u << 2;
inline constexpr std::uint16_t kStatusEmergencyStop = 1u << 3;
inline constexpr std::uint16_t kStatusWatchdogTripped = 1u << 4;

// The first latched fault; the status word's fault bit is set while it is not kNone.
enum class FaultCode : std::uint16_t {
    kNone = 0,
    kWatchdog = 1,       // no heartbeat change within the watchdog timeout
    kPositionLimit = 2,  // a setpoint outside the axis's reach (kFaultAxes says which)
    kEmergencyStop = 3,  // the e-stop register was asserted
};
// "none", "watchdog", "position limit", "emergency stop", or "unknown".
std::string_view FaultCodeName(std::uint16_t code);

// Offset of an axis's setpoint (in the command block), encoder or velocity (in the status
// block): its high word.
constexpr int SetpointOffset(Axis axis) { return kSetpoints + 2 * Index(axis); }
constexpr int EncoderOffset(Axis axis) { return kEncoders + 2 * Index(axis); }
constexpr int VelocityOffset(Axis axis) { return kVelocities + 2 * Index(axis); }

// Two registers, high word first.
inline void PutU32(std::uint16_t* dest, std::uint32_t value) {
    dest[0] = static_cast<std::uint16_t>(value >> 16);
    dest[1] = static_cast<std::uint16_t>(value & 0xFFFFu);
}
inline std::uint32_t GetU32(const std::uint16_t* src) {
    return (static_cast<std::uint32_t>(src[0]) << 16) | src[1];
}
inline void PutI32(std::uint16_t* dest, std::int32_t value) {
    PutU32(dest, static_cast<std::uint32_t>(value));
}
inline std::int32_t GetI32(const std::uint16_t* src) {
    return static_cast<std::int32_t>(GetU32(src));
}

}  // namespace regs

// The largest |position| a register must hold: 6.1 m, the enclosure's height (x 5.79,
// y 5.49 m); every angle lies within 3.2 rad. Counts of position_unit must reach it in int32.
inline constexpr double kRegisterReachM = 6.1;
inline constexpr double kRegisterReachRad = 3.2;

// A field of RegisterLayout that makes it unusable, and why.
struct LayoutError {
    std::string_view field;  // "command_base", "status_base" or "position_unit"
    std::string reason;      // "must lie in [0, 65515] (got 70000)"
};

// Where a rig's two blocks are and what one position count is. The default is the SISTR map
// of docs/register-map.md.
struct RegisterLayout {
    int command_base = 0x0000;    // protocol address (0-based) of the command block
    int status_base = 0x0100;     // protocol address (0-based) of the status block
    double position_unit = 1e-6;  // m (x, y, z) or rad (roll, pitch, yaw) per count, > 0

    // Each block inside addresses 0..65535, the blocks disjoint, and position_unit > 0 and
    // coarse enough that +-kRegisterReachM fits int32. The first violation, or nothing.
    std::optional<LayoutError> Check() const;
    // Throws sistr::Error naming the field and its value when Check() finds a violation.
    void Validate() const;

    int CommandAddress(int offset) const { return command_base + offset; }
    int StatusAddress(int offset) const { return status_base + offset; }
    // One past the highest address of either block: the size of a mapping from address 0.
    int MapEnd() const;

    // SI (m, rad, m/s, rad/s) to counts, rounded to nearest and saturated to int32.
    std::int32_t ToCounts(double si) const;
    double FromCounts(std::int32_t counts) const { return counts * position_unit; }

    bool operator==(const RegisterLayout&) const = default;
};

}  // namespace sistr::rig
