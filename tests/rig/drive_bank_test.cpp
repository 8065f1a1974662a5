#include "drive_bank.hpp"

#include <gtest/gtest.h>
#include <modbus.h>

#include <cmath>
#include <vector>

#include "sistr/core/error.hpp"

namespace sistr::rig {
namespace {

using Clock = DriveBank::Clock;
using namespace std::chrono_literals;

const RegisterLayout kCountsMap;  // the default: 1 um / 1 urad counts

std::uint16_t StatusAt(const DriveBank& bank, int offset) {
    return bank.Status()[static_cast<std::size_t>(offset)];
}
double VelocityOf(const DriveBank& bank, Axis axis) {
    return kCountsMap.FromCounts(regs::GetI32(&bank.Status()[regs::VelocityOffset(axis)]));
}
double EncoderOf(const DriveBank& bank, Axis axis) {
    return kCountsMap.FromCounts(regs::GetI32(&bank.Status()[regs::EncoderOffset(axis)]));
}

void WriteOne(DriveBank& bank, int reg, std::uint16_t value, Clock::time_point now) {
    ASSERT_EQ(bank.CheckWrite(reg, &value, 1), 0);
    bank.ApplyWrite(reg, &value, 1, now);
}

// Stepped, 10 ms period, enabled.
void EnableStepped(DriveBank& bank, Clock::time_point now) {
    std::vector<std::uint16_t> config(regs::kConfigCount);
    config[regs::kControlWord] = regs::kControlEnable | regs::kControlFaultReset;
    config[regs::kClockMode] = static_cast<std::uint16_t>(regs::ClockModeValue::kStepped);
    regs::PutU32(&config[regs::kCyclePeriodUs], 10'000);
    config[regs::kWatchdogTimeoutMs] = 200;
    ASSERT_EQ(bank.CheckWrite(regs::kConfigOffset, config.data(), regs::kConfigCount), 0);
    bank.ApplyWrite(regs::kConfigOffset, config.data(), regs::kConfigCount, now);
}

// One controller cycle: heartbeat and counter k, x setpoint, other axes at home, in counts of
// `layout`'s unit.
void Cycle(DriveBank& bank, std::uint32_t k, double x, Clock::time_point now,
           const RegisterLayout& layout = kCountsMap) {
    std::vector<std::uint16_t> block(regs::kCyclicCount);
    block[0] = static_cast<std::uint16_t>(k);
    regs::PutU32(&block[regs::kCycleCounter - regs::kCyclicOffset], k);
    const Pose home = DriveEmulatorConfig{}.home;
    for (Axis axis : kAllAxes) {
        const double value = axis == Axis::kX ? x : home[axis];
        regs::PutI32(&block[regs::SetpointOffset(axis) - regs::kCyclicOffset],
                     layout.ToCounts(value));
    }
    bank.ApplyWrite(regs::kCyclicOffset, block.data(), regs::kCyclicCount, now);
}

DriveEmulatorConfig NoiselessConfig() {
    DriveEmulatorConfig config;
    config.encoder_noise_m = 0.0;
    config.encoder_noise_rad = 0.0;
    return config;
}

TEST(DriveBank, RefusesAHomeOutsideTheReach) {
    DriveEmulatorConfig config;
    config.home[Axis::kX] = 0.0;  // x reaches from 0.15 m
    EXPECT_THROW(DriveBank(config, Clock::now()), Error);
}

TEST(DriveBank, SteppedDrivesAdvanceByTheCycleCounterNotByWallTime) {
    const auto t0 = Clock::now();
    DriveBank bank(NoiselessConfig(), t0);
    const double x0 = DriveEmulatorConfig{}.home[Axis::kX];
    EnableStepped(bank, t0);
    // 0.1 m/s from x0: the counter moves by 1 per 10 ms, the wall clock stands still.
    for (std::uint32_t k = 0; k <= 300; ++k) Cycle(bank, k, x0 + 0.001 * k, t0);
    EXPECT_NEAR(EncoderOf(bank, Axis::kX), x0 + 0.300, 1e-6);
    EXPECT_NEAR(VelocityOf(bank, Axis::kX), 0.1, 1e-6);
    EXPECT_EQ(regs::GetU32(&bank.Status()[regs::kCycleEcho]), 300u);
}

TEST(DriveBank, EachSteppedCycleReportsItsRunTimeAndTheTruePoseBeforeEncoderNoise) {
    const auto t0 = Clock::now();
    DriveEmulatorConfig config;  // with the nominal encoder noise: the hook must not see it
    std::vector<std::pair<double, Pose>> reported;
    config.on_stepped_cycle = [&](double t, const Pose& pose) { reported.emplace_back(t, pose); };
    DriveBank bank(config, t0);
    const double x0 = config.home[Axis::kX];
    EnableStepped(bank, t0);
    for (std::uint32_t k = 0; k <= 100; ++k) Cycle(bank, k, x0 + 0.001 * k, t0);
    ASSERT_EQ(reported.size(), 101u);
    // 10 ms cycles: cycle k stands for t = k * 0.01 s; 0.1 m/s is followed with no lag.
    EXPECT_NEAR(reported[100].first, 1.0, 1e-12);
    EXPECT_NEAR(reported[100].second[Axis::kX], x0 + 0.100, 1e-12);
    EXPECT_NEAR(reported[50].second[Axis::kX], x0 + 0.050, 1e-12);
    EXPECT_GT(std::abs(EncoderOf(bank, Axis::kX) - (x0 + 0.100)), 0.0);  // the encoder is noisy
}

TEST(DriveBank, WatchdogStopsTheDrivesWhenTheHeartbeatStops) {
    const auto t0 = Clock::now();
    DriveBank bank(NoiselessConfig(), t0);
    EnableStepped(bank, t0);
    Cycle(bank, 1, DriveEmulatorConfig{}.home[Axis::kX], t0 + 10ms);
    bank.Tick(t0 + 200ms);  // 190 ms after the last heartbeat: still inside 200 ms
    EXPECT_TRUE(StatusAt(bank, regs::kStatusWord) & regs::kStatusEnabled);
    bank.Tick(t0 + 215ms);
    EXPECT_EQ(StatusAt(bank, regs::kFaultCode),
              static_cast<std::uint16_t>(regs::FaultCode::kWatchdog));
    EXPECT_TRUE(StatusAt(bank, regs::kStatusWord) & regs::kStatusWatchdogTripped);
    EXPECT_FALSE(StatusAt(bank, regs::kStatusWord) & regs::kStatusEnabled);
    EXPECT_EQ(bank.Command()[regs::kControlWord] & regs::kControlEnable, 0);
    // A fault reset with enable clears it.
    WriteOne(bank, regs::kControlWord, regs::kControlEnable | regs::kControlFaultReset, t0 + 220ms);
    EXPECT_EQ(StatusAt(bank, regs::kFaultCode), 0);
    EXPECT_TRUE(StatusAt(bank, regs::kStatusWord) & regs::kStatusEnabled);
}

TEST(DriveBank, EmergencyStopHaltsAtOnceAndLatchesUntilReleasedAndReset) {
    const auto t0 = Clock::now();
    DriveBank bank(NoiselessConfig(), t0);
    const double x0 = DriveEmulatorConfig{}.home[Axis::kX];
    EnableStepped(bank, t0);
    for (std::uint32_t k = 0; k <= 100; ++k) Cycle(bank, k, x0 + 0.001 * k, t0);
    ASSERT_GT(VelocityOf(bank, Axis::kX), 0.09);
    WriteOne(bank, regs::kEmergencyStop, 1, t0);
    EXPECT_EQ(VelocityOf(bank, Axis::kX), 0.0);
    EXPECT_TRUE(StatusAt(bank, regs::kStatusWord) & regs::kStatusEmergencyStop);
    WriteOne(bank, regs::kControlWord, regs::kControlEnable | regs::kControlFaultReset, t0);
    EXPECT_TRUE(StatusAt(bank, regs::kStatusWord) & regs::kStatusEmergencyStop);  // still asserted
    WriteOne(bank, regs::kEmergencyStop, 0, t0);
    WriteOne(bank, regs::kControlWord, regs::kControlEnable | regs::kControlFaultReset, t0);
    EXPECT_EQ(StatusAt(bank, regs::kStatusWord) & regs::kStatusEmergencyStop, 0);
    EXPECT_TRUE(StatusAt(bank, regs::kStatusWord) & regs::kStatusEnabled);
}

TEST(DriveBank, ASetpointOutsideTheReachIsAPositionLimitFaultNamingTheAxis) {
    const auto t0 = Clock::now();
    DriveBank bank(NoiselessConfig(), t0);
    EnableStepped(bank, t0);
    Cycle(bank, 0, 7.0, t0);  // x reaches to 5.64 m
    Cycle(bank, 1, 7.0, t0);
    EXPECT_EQ(StatusAt(bank, regs::kFaultCode),
              static_cast<std::uint16_t>(regs::FaultCode::kPositionLimit));
    EXPECT_EQ(StatusAt(bank, regs::kFaultAxes), 1u << Index(Axis::kX));
}

TEST(DriveBank, RejectsValuesOutsideTheirRegistersRangeWithException03) {
    DriveBank bank(DriveEmulatorConfig{}, Clock::now());
    const std::uint16_t clock_mode = 2;
    EXPECT_EQ(bank.CheckWrite(regs::kClockMode, &clock_mode, 1),
              MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
    const std::uint16_t estop = 5;
    EXPECT_EQ(bank.CheckWrite(regs::kEmergencyStop, &estop, 1),
              MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
    const std::uint16_t zero_period[2] = {0, 0};
    EXPECT_EQ(bank.CheckWrite(regs::kCyclePeriodUs, zero_period, 2),
              MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
    const std::uint16_t control = 0x80;
    EXPECT_EQ(bank.CheckWrite(regs::kControlWord, &control, 1),
              MODBUS_EXCEPTION_ILLEGAL_DATA_VALUE);
    const std::uint16_t stepped = 1;
    EXPECT_EQ(bank.CheckWrite(regs::kClockMode, &stepped, 1), 0);
}

TEST(DriveBank, EncodersCarryGaussianNoiseOfTheConfiguredDeviation) {
    const auto t0 = Clock::now();
    DriveBank bank(DriveEmulatorConfig{}, t0);
    const double x0 = DriveEmulatorConfig{}.home[Axis::kX];
    EnableStepped(bank, t0);
    double sum = 0.0, sum_sq = 0.0;
    constexpr int kCycles = 4000;
    for (std::uint32_t k = 0; k < kCycles; ++k) {
        Cycle(bank, k, x0, t0);
        const double e = EncoderOf(bank, Axis::kX) - x0;
        sum += e;
        sum_sq += e * e;
    }
    const double mean = sum / kCycles;
    const double sd = std::sqrt(sum_sq / kCycles - mean * mean);
    // sd 1 mm (+ 1 um quantisation); standard errors 16 um on the mean, ~1.1 % on the sd.
    EXPECT_NEAR(mean, 0.0, 6e-5);
    EXPECT_NEAR(sd, 0.001, 5e-5);
}

DriveEmulatorConfig TenMicrometreConfig(double noise_m) {
    DriveEmulatorConfig config;
    config.encoder_noise_m = noise_m;
    config.encoder_noise_rad = 0.0;
    config.layout.position_unit = 1e-5;
    return config;
}

std::int32_t RawStatus(const DriveBank& bank, int offset) {
    return regs::GetI32(&bank.Status()[static_cast<std::size_t>(offset)]);
}

TEST(DriveBank, CountsSetpointsEncodersAndVelocitiesInTheLayoutsTenMicrometreUnit) {
    const DriveEmulatorConfig config = TenMicrometreConfig(0.0);
    const RegisterLayout& layout = config.layout;
    const auto t0 = Clock::now();
    DriveBank bank(config, t0);
    const double x0 = config.home[Axis::kX];  // 2.9 m: 290 000 counts of 10 um
    EXPECT_EQ(RawStatus(bank, regs::EncoderOffset(Axis::kX)), 290'000);
    EXPECT_EQ(regs::GetI32(&bank.Command()[regs::SetpointOffset(Axis::kX)]), 290'000);
    EnableStepped(bank, t0);
    for (std::uint32_t k = 0; k <= 300; ++k) Cycle(bank, k, x0 + 0.001 * k, t0, layout);
    EXPECT_EQ(RawStatus(bank, regs::VelocityOffset(Axis::kX)), 10'000);  // 0.1 m/s
    // Held at 3.2000437 m: sent as 320 004 counts, i.e. 3.20004 m, which the drive reaches.
    for (std::uint32_t k = 301; k <= 500; ++k) Cycle(bank, k, x0 + 0.3000437, t0, layout);
    EXPECT_EQ(RawStatus(bank, regs::EncoderOffset(Axis::kX)), 320'004);
    EXPECT_EQ(RawStatus(bank, regs::VelocityOffset(Axis::kX)), 0);
}

TEST(DriveBank, OneMillimetreOfEncoderNoiseIsAHundredTenMicrometreCounts) {
    const DriveEmulatorConfig config = TenMicrometreConfig(0.001);
    const auto t0 = Clock::now();
    DriveBank bank(config, t0);
    const double x0 = config.home[Axis::kX];
    EnableStepped(bank, t0);
    double sum = 0.0, sum_sq = 0.0;
    constexpr int kCycles = 4000;
    for (std::uint32_t k = 0; k < kCycles; ++k) {
        Cycle(bank, k, x0, t0, config.layout);
        const double e = RawStatus(bank, regs::EncoderOffset(Axis::kX)) - 290'000.0;
        sum += e;
        sum_sq += e * e;
    }
    const double mean = sum / kCycles;
    const double sd = std::sqrt(sum_sq / kCycles - mean * mean);
    // sd 1 mm / 10 um = 100 counts (quantisation adds 1/12 count^2); standard errors 1.6
    // counts on the mean, ~1.1 % on the sd. With 1 um counts the sd would read 1000.
    EXPECT_NEAR(mean, 0.0, 6.0);
    EXPECT_NEAR(sd, 100.0, 5.0);
}

TEST(DriveBank, RefusesALayoutWhoseBlocksOverlap) {
    DriveEmulatorConfig config;
    config.layout.status_base = 0x0010;  // inside the 21-register command block
    EXPECT_THROW(DriveBank(config, Clock::now()), Error);
}

}  // namespace
}  // namespace sistr::rig
