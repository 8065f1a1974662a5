// The measured-value modes end to end: emulator and logger in one process over loopback TCP.
// On the accelerated clock the scans' run times show the mode's rate exactly; on the wall clock
// the telegrams' arrivals show the baud-limited rate within 5 %, which no other mode's rate
// is close to (38400 baud, 180 / 0.5 deg: all values 5.24/s, a mean of 10 scans 3.75/s, values
// 1-10 37.5/s).
#include <gtest/gtest.h>

#include <cmath>

#include "sistr/core/error.hpp"
#include "sistr/sensor/lms_emulator.hpp"
#include "sistr/sensor/lms_logger.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"

namespace sistr::sensor {
namespace modes_test {  // named: the unity build joins this file with other LMS tests

// Every value is the sweep count t * 75 at which the scan was measured.
class SweepStampSource : public ScanSource {
  public:
    bool Measure(double t_s, const LmsVariant& variant, MeasuredScan& scan) override {
        scan.values.assign(static_cast<std::size_t>(variant.BeamCount()),
                           static_cast<std::uint16_t>(std::lround(t_s * 75.0)));
        return true;
    }
};

struct Logged {
    std::vector<MeasuredScan> scans;
    std::vector<LmsScanInfo> infos;
    LmsLoggerCounters counters;
    LmsHandshake handshake;
};

LmsLoggerConfig Config(int port, int baud, LmsVariant variant, LmsOutput output, bool wall) {
    LmsLoggerConfig config;
    config.endpoint = LmsEndpoint::Tcp("127.0.0.1:" + std::to_string(port));
    config.baud = baud;
    config.variant = variant;
    config.output = output;
    config.anchor = LmsAnchor::AtRunTime(0.0);
    config.unwrap_by_arrival = wall;
    return config;
}

Logged Log(const LmsLoggerConfig& config, std::uint64_t n) {
    LmsLogger logger(config);
    Logged r;
    r.handshake = logger.Handshake();
    logger.Run(
        [&](const MeasuredScan& s, const LmsScanInfo& info) {
            r.scans.push_back(s);
            r.infos.push_back(info);
        },
        n, 5.0);
    r.counters = logger.Counters();
    return r;
}

Logged Accelerated(LmsVariant variant, int baud, LmsOutput output, std::uint64_t n) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{variant}, LmsClockMode::kAccelerated});
    const int port = emulator.StartTcp(0);
    Logged r = Log(Config(port, baud, variant, output, false), n);
    emulator.Stop();
    return r;
}

TEST(LmsModesEndToEnd, AMeanOfTenIsTheMeanOfTheTenScansBeforeIt) {
    const Logged r = Accelerated({180, 50, true}, 38400, MakeOutput(10, 0, 0, false), 8);
    ASSERT_EQ(r.scans.size(), 8u);
    for (const MeasuredScan& s : r.scans) {
        // Scans at sweeps last - 18, last - 16, ..., last: their mean is last - 9.
        const auto last = static_cast<int>(std::lround(s.t_s * 75.0));
        EXPECT_EQ(s.values[0], last - 9);
        EXPECT_EQ(s.values[360], last - 9);
    }
    for (std::size_t k = 1; k < r.scans.size(); ++k) {
        // 3.75 means/s: the line (0.191 s a telegram) is faster than 10 scans (0.267 s).
        EXPECT_NEAR(r.scans[k].t_s - r.scans[k - 1].t_s, 20.0 / 75.0, 1e-9);
    }
    EXPECT_EQ(r.counters.dropped_scans, 0u);
}

TEST(LmsModesEndToEnd, ASubRangeFillsOnlyItsBeamsAndStreamsEveryScan) {
    const Logged r = Accelerated({180, 50, true}, 38400, MakeOutput(0, 1, 10, false), 30);
    ASSERT_EQ(r.scans.size(), 30u);
    for (const MeasuredScan& s : r.scans) {
        ASSERT_EQ(s.values.size(), 361u);
        EXPECT_EQ(s.values[9], std::lround(s.t_s * 75.0));
        EXPECT_EQ(RecordedRange(s.values[10], kLmsMeasuring8m80m), 0);  // not measured
    }
    // 35 bytes a telegram: 9.1 ms, so every scan of 37.5/s, even at 38400 baud.
    EXPECT_NEAR(29.0 / (r.scans.back().t_s - r.scans.front().t_s), 37.5, 1e-6);
    EXPECT_EQ(r.counters.dropped_scans, 0u);
}

TEST(LmsModesEndToEnd, QuarterDegreePartialScansMergeIntoFullScansWithTheirOffsets) {
    const Logged r = Accelerated({100, 25, true}, 500000, MakeOutput(0, 0, 0, true), 12);
    ASSERT_EQ(r.scans.size(), 12u);
    for (const MeasuredScan& s : r.scans) {
        // Beam b was measured by sweep b mod 4 of its scan: 0.25 deg offsets interlaced.
        const auto last = static_cast<int>(std::lround(s.t_s * 75.0));
        ASSERT_EQ(s.values.size(), 401u);
        for (std::size_t b = 0; b < s.values.size(); ++b)
            ASSERT_EQ(s.values[b], last - 3 + static_cast<int>(b % 4)) << b;
    }
    for (std::size_t k = 1; k < r.scans.size(); ++k)
        EXPECT_NEAR(r.scans[k].t_s - r.scans[k - 1].t_s, 4.0 / 75.0, 1e-9);
    EXPECT_EQ(r.counters.dropped_scans, 0u);
}

TEST(LmsModesEndToEnd, AConfigurationSurvivesAReconnect) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{}, LmsClockMode::kAccelerated});
    const int port = emulator.StartTcp(0);
    LmsLoggerConfig first = Config(port, 500000, {180, 50, true}, {}, false);
    EXPECT_TRUE(Log(first, 2).handshake.configuration_written);  // indices switched on
    LmsLoggerConfig second = first;
    second.real_time_indices = false;  // asks for nothing: reads what the unit kept
    const Logged again = Log(second, 2);
    EXPECT_FALSE(again.handshake.configuration_written);
    EXPECT_TRUE(again.handshake.real_time_indices);
    EXPECT_TRUE(again.infos.front().real_time_index.has_value());
    emulator.Stop();
}

TEST(LmsModesEndToEnd, TheLoggerRefusesASubRangePastTheLastValueBeforeConnecting) {
    LmsLoggerConfig config =
        Config(1, 500000, {180, 50, true}, MakeOutput(0, 1, 362, false), false);
    EXPECT_THROW(LmsLogger logger(config), Error);
}

// Scans delivered per second of wall time, from the first to the k-th arrival.
// `dropped`, when given, receives the logger's dropped-scan count.
double WallRate(LmsOutput output, std::uint64_t k, int baud = 38400,
                LmsVariant variant = {180, 50, true}, std::uint64_t* dropped = nullptr) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{variant}, LmsClockMode::kWall});
    const int port = emulator.StartTcp(0);
    const Logged r = Log(Config(port, baud, variant, output, true), k);
    if (dropped != nullptr) *dropped = r.counters.dropped_scans;
    emulator.Stop();
    EXPECT_EQ(r.scans.size(), k);
    return static_cast<double>(k - 1) / (r.infos.back().arrival_s - r.infos.front().arrival_s);
}

TEST(LmsModesWallClock, At38400BaudAllValuesArriveAt5Point24PerSecond) {
    // 733 bytes framed (LEN 727: B0, count, 722, index, status) * 10 bits / 38400 baud.
    const double expected = 38400.0 / (733.0 * 10.0);
    EXPECT_NEAR(WallRate({}, 10), expected, 0.05 * expected);
}

TEST(LmsModesWallClock, At38400BaudAMeanOfTenArrivesAt3Point75PerSecond) {
    // One mean per 10 scans of 2 sweeps at 75 Hz; its 734 bytes take 0.191 s, less than that.
    const double expected = 75.0 / 20.0;
    EXPECT_NEAR(WallRate(MakeOutput(10, 0, 0, false), 7), expected, 0.05 * expected);
}

TEST(LmsModesWallClock, At38400BaudValues1To10ArriveWithEveryScan) {
    // 35 bytes framed (LEN 29: B7, first, last, count, 20, index, status): 9.1 ms < 26.7 ms.
    const double expected = 75.0 / 2.0;
    EXPECT_NEAR(WallRate(MakeOutput(0, 1, 10, false), 40), expected, 0.05 * expected);
}

TEST(LmsModesWallClock, At500000BaudEveryQuarterDegreeSweepArrivesAndMergesAt18Point75PerSecond) {
    // 100 / 0.25 deg partial scans: 101 or 100 values + index, 213 or 211 bytes framed, 4.3 ms
    // on the line against 13.3 ms a sweep, so all 75 sweeps/s arrive; four make a scan.
    const double expected = 75.0 / 4.0;
    std::uint64_t dropped = 1;
    EXPECT_NEAR(WallRate(MakeOutput(0, 0, 0, true), 20, 500000, {100, 25, true}, &dropped),
                expected, 0.05 * expected);
    EXPECT_EQ(dropped, 0u);
}

}  // namespace modes_test
}  // namespace sistr::sensor
