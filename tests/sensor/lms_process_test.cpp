// The emulator in a child process (lms_emulator_process, wall clock, demo floor scene 2 m below
// the sensor) and the logger in the test, over a real pseudo-terminal and over TCP.
#include <gtest/gtest.h>

#include <cmath>

#include "child_process.hpp"
#include "sistr/sensor/lms_emulator.hpp"
#include "sistr/sensor/lms_logger.hpp"

namespace sistr::sensor {
namespace {

struct Logged {
    std::vector<MeasuredScan> scans;
    std::vector<LmsScanInfo> infos;
    LmsLoggerCounters counters;
};

Logged LogFromChild(const std::string& transport, std::uint64_t n) {
    std::vector<std::string> argv{LMS_EMULATOR_PROCESS, "--pty"};
    if (transport == "tcp") argv = {LMS_EMULATOR_PROCESS, "--tcp", "0"};
    testing::ChildProcess child(argv);
    const auto line = child.ReadLine(std::chrono::seconds(10));
    EXPECT_TRUE(line.has_value());
    if (!line) return {};
    const std::string prefix = "lms emulator: " + transport + " ";
    EXPECT_EQ(line->rfind(prefix, 0), 0u) << *line;
    const std::string where = line->substr(prefix.size());
    LmsLoggerConfig config;
    config.endpoint = transport == "pty" ? LmsEndpoint::Serial(where) : LmsEndpoint::Tcp(where);
    config.baud = 500000;
    config.anchor = LmsAnchor::AtFirstArrival();
    LmsLogger logger(config);
    logger.Handshake();
    Logged logged;
    logger.Run(
        [&](const MeasuredScan& s, const LmsScanInfo& i) {
            logged.scans.push_back(s);
            logged.infos.push_back(i);
        },
        n, 5.0);
    logged.counters = logger.Counters();
    child.Signal(SIGTERM);
    EXPECT_EQ(child.Wait(std::chrono::seconds(10)), std::optional<int>(0));
    return logged;
}

void ExpectCleanFloorStream(const Logged& logged, std::uint64_t n) {
    ASSERT_EQ(logged.scans.size(), n);
    const double period_s = 2.0 / 75.0;  // 180 deg / 0.5 deg: two sweeps
    for (std::size_t k = 1; k < n; ++k) {
        EXPECT_NEAR(logged.scans[k].t_s - logged.scans[k - 1].t_s, period_s, 1e-9) << k;
    }
    // The mirror paces the stream: n scans cannot arrive faster than (n - 1) periods.
    EXPECT_GT(logged.infos.back().arrival_s - logged.infos.front().arrival_s,
              0.8 * static_cast<double>(n - 1) * period_s);
    EXPECT_EQ(logged.counters.dropped_scans, 0u);
    EXPECT_EQ(logged.counters.stream.crc_failures, 0u);
    EXPECT_EQ(logged.counters.stream.garbage_bytes, 0u);
    EXPECT_EQ(logged.counters.malformed_scans, 0u);
    // Floor 2 m below: middle beam 2 m, beams at +-60 deg 2 / cos 60 = 4 m, sd 11 mm; the
    // beams at +-90 deg never reach it (8183, recorded as no return).
    const auto& values = logged.scans.back().values;
    ASSERT_EQ(values.size(), 361u);
    EXPECT_NEAR(values[180], 2000.0, 60.0);
    EXPECT_NEAR(values[60], 4000.0, 60.0);
    EXPECT_NEAR(values[300], 4000.0, 60.0);
    EXPECT_EQ(values[0], kLmsAboveMaximum);
    EXPECT_EQ(RecordedRange(values[0]), 0);
}

TEST(LmsProcesses, TheLoggerInitialisesAndStreamsFromAnEmulatorOnAPseudoTerminal) {
    ExpectCleanFloorStream(LogFromChild("pty", 25), 25);
}

TEST(LmsProcesses, TheLoggerInitialisesAndStreamsFromAnEmulatorOverTcp) {
    ExpectCleanFloorStream(LogFromChild("tcp", 25), 25);
}

}  // namespace
}  // namespace sistr::sensor
