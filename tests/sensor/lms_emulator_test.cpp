// Emulator and logger in one process over loopback TCP, on the accelerated clock: timestamps
// from the real-time index, the serial line's throughput limit, the variants, NAK.
#include "sistr/sensor/lms_emulator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sistr/sensor/lms_logger.hpp"

namespace sistr::sensor {
namespace {

// Writes its own sweep count t * 75 into value 0, so each received scan says when it was taken.
class SweepStampSource : public ScanSource {
  public:
    bool Measure(double t_s, const LmsVariant& variant, MeasuredScan& scan) override {
        scan.values.assign(static_cast<std::size_t>(variant.BeamCount()), 1500);
        scan.values[0] = static_cast<std::uint16_t>(std::lround(t_s * 75.0));
        return true;
    }
};

struct Received {
    std::vector<MeasuredScan> scans;
    LmsLoggerCounters counters;
    LmsHandshake handshake;
};

Received Log(LmsEmulator& emulator, int baud, LmsVariant variant, std::uint64_t n) {
    const int port = emulator.StartTcp(0);
    LmsLoggerConfig config;
    config.endpoint = LmsEndpoint::Tcp("127.0.0.1:" + std::to_string(port));
    config.baud = baud;
    config.variant = variant;
    config.anchor = LmsAnchor::AtRunTime(0.0);
    config.unwrap_by_arrival = false;  // the accelerated run clock is not the wall clock
    LmsLogger logger(config);
    Received r;
    r.handshake = logger.Handshake();
    logger.Run([&](const MeasuredScan& s, const LmsScanInfo&) { r.scans.push_back(s); }, n, 5.0);
    r.counters = logger.Counters();
    emulator.Stop();
    return r;
}

TEST(LmsEmulatorLogger, TimestampsEveryScanAtTheSweepItCompletedOn) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{}, LmsClockMode::kAccelerated});
    const Received r = Log(emulator, 500000, {180, 50, true}, 100);
    ASSERT_EQ(r.scans.size(), 100u);
    EXPECT_TRUE(r.handshake.configuration_written);  // real-time indices are off at power-on
    EXPECT_TRUE(r.handshake.real_time_indices);
    EXPECT_EQ(r.handshake.type, "LMS200;30106");
    for (std::size_t k = 0; k < r.scans.size(); ++k) {
        // 0.5 deg: two sweeps per scan; scan k (from 1) completes at 2k / 75 s.
        EXPECT_NEAR(r.scans[k].t_s, 2.0 * static_cast<double>(k + 1) / 75.0, 1e-9) << k;
        EXPECT_NEAR(r.scans[k].t_s, r.scans[k].values[0] / 75.0, 1e-9) << k;
    }
    EXPECT_EQ(r.counters.dropped_scans, 0u);
    EXPECT_EQ(r.counters.stream.crc_failures, 0u);
    EXPECT_EQ(r.counters.stream.garbage_bytes, 0u);
}

TEST(LmsEmulatorLogger, At38400BaudTheLineCarriesAboutFiveOf37Point5ScansPerSecond) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{}, LmsClockMode::kAccelerated});
    const Received r = Log(emulator, 38400, {180, 50, true}, 30);
    ASSERT_EQ(r.scans.size(), 30u);
    // 361 values + index: LEN 1 + 2 + 722 + 1 + 1 = 727, 733 bytes framed, 10 bits each.
    const double wire_s = 733.0 * 10.0 / 38400.0;
    const double rate = 29.0 / (r.scans.back().t_s - r.scans.front().t_s);
    EXPECT_NEAR(rate, 1.0 / wire_s, 0.25);  // 5.24 scans/s of run time
    const double missing = (r.scans.back().values[0] - r.scans.front().values[0]) / 2.0 - 29.0;
    EXPECT_EQ(static_cast<double>(r.counters.dropped_scans), missing);
    EXPECT_GT(r.counters.dropped_scans, 29u * 5u);
}

TEST(LmsEmulatorLogger, At500000BaudEveryScanOf37Point5PerSecondArrives) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{}, LmsClockMode::kAccelerated});
    const Received r = Log(emulator, 500000, {180, 50, true}, 75);
    ASSERT_EQ(r.scans.size(), 75u);
    EXPECT_NEAR(74.0 / (r.scans.back().t_s - r.scans.front().t_s), 37.5, 1e-6);
    EXPECT_EQ(emulator.Counters().scans_skipped, 0u);
}

TEST(LmsEmulatorLogger, QuarterDegreeScansInCentimetresTakeFourSweeps) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{}, LmsClockMode::kAccelerated});
    const Received r = Log(emulator, 500000, {100, 25, false}, 10);
    ASSERT_EQ(r.scans.size(), 10u);
    EXPECT_EQ(r.scans[0].values.size(), 401u);
    EXPECT_FALSE(r.handshake.variant.millimetres);
    for (std::size_t k = 1; k < r.scans.size(); ++k) {
        EXPECT_NEAR(r.scans[k].t_s - r.scans[k - 1].t_s, 4.0 / 75.0, 1e-9);
    }
}

TEST(LmsEmulatorLogger, AnUnknownCommandOverTcpIsAnsweredWithNak) {
    SweepStampSource source;
    LmsEmulator emulator(source, {{}, LmsClockMode::kAccelerated});
    const int port = emulator.StartTcp(0);
    auto link = OpenTcpLink("127.0.0.1", port);
    link->Write(EncodeTelegram(kLmsDeviceAddress, std::vector<std::uint8_t>{0x99}));
    std::uint8_t byte = 0;
    std::size_t n = 0;
    for (int i = 0; i < 100 && n == 0; ++i) n = link->Read(std::span(&byte, 1), 0.05);
    ASSERT_EQ(n, 1u);
    EXPECT_EQ(byte, kLmsNak);
    emulator.Stop();
    EXPECT_EQ(emulator.Counters().naks, 1u);
}

}  // namespace
}  // namespace sistr::sensor
