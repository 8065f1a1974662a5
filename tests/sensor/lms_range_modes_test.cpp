// Ranges beyond 8.18 m (issue 23): a scan source gives ranges in the units without the 13-bit
// limit and its no-return / error outcomes as named codes (scan_source.hpp); the device encodes
// them for its measuring mode. Byte for byte on the device, then end to end over loopback TCP
// through the logger, which switches the unit's measuring mode in its handshake.
#include <gtest/gtest.h>

#include <array>

#include "lms_device_reply.hpp"
#include "sistr/sensor/lms_device.hpp"
#include "sistr/sensor/lms_emulator.hpp"
#include "sistr/sensor/lms_logger.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"

namespace sistr::sensor {
namespace range_modes_test {  // named: the unity build joins this file with other LMS tests

using Bytes = std::vector<std::uint8_t>;

using lms_test::Reply;

// The first value's two bytes (little-endian) of the 0xB0 telegram a 100 / 1 deg unit in
// `measuring_mode` and `units` streams for a scan whose first value is `source_value`.
Bytes FirstValueBytes(std::uint8_t measuring_mode, std::uint8_t units, std::uint16_t source_value) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, units == kLmsUnitsMm}});
    if (measuring_mode != kLmsMeasuring8m80m || units != kLmsUnitsMm) {
        EXPECT_EQ(Reply(device, {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'}),
                  (Bytes{0xA0, 0x00, 0x10}));
        LmsConfig c = device.Config();
        c.measuring_mode = measuring_mode;
        c.units = units;
        const auto written = DecodeConfigWriteReply(Reply(device, Encode(ConfigWrite{c})));
        EXPECT_TRUE(written && written.value.accepted);
    }
    EXPECT_EQ(Reply(device, {0x20, 0x24}), (Bytes{0xA0, 0x00, 0x10}));
    MeasuredScan scan{0.0, std::vector<std::uint16_t>(101, 500)};
    scan.values[0] = source_value;
    const auto telegram = device.StreamTelegram(scan, 1);
    // STX ADDR LEN LEN | B0 count count | value 0
    return {telegram->begin() + 7, telegram->begin() + 9};
}

TEST(LmsRangeModes, TwelveMetresIn16mModeAre12000With14RangeBits) {
    // 12000 = 0x2EE0: bit 13 is a range bit in 16 m mode; fields A and B (1 m, 2 m) clear.
    EXPECT_EQ(FirstValueBytes(0x04, kLmsUnitsMm, 12000), (Bytes{0xE0, 0x2E}));
    EXPECT_EQ(RecordedRange(0x2EE0, 0x04), 12000);
    EXPECT_EQ(FirstValueBytes(0x03, kLmsUnitsMm, 12000), (Bytes{0xE0, 0x2E}));
}

TEST(LmsRangeModes, TwelveMetresIn8mModeAreAboveMaximum) {
    // The unit's start mode: 8183 = 0x1FF7, as a real unit in 8 m mode says; recorded 0.
    EXPECT_EQ(FirstValueBytes(0x00, kLmsUnitsMm, 12000), (Bytes{0xF7, 0x1F}));
    EXPECT_EQ(RecordedRange(0x1FF7, 0x00), 0);
    // The longest range the 8 m mode sends, and one unit more.
    EXPECT_EQ(FirstValueBytes(0x00, kLmsUnitsMm, 8182), (Bytes{0xF6, 0x1F}));
    EXPECT_EQ(FirstValueBytes(0x00, kLmsUnitsMm, 8183), (Bytes{0xF7, 0x1F}));
}

TEST(LmsRangeModes, ThirtyMetresIn32mModeAre30000With15RangeBits) {
    // 30000 = 0x7530 in 0x06 (field A at bit 15, clear) and 0x05; 16 m mode: above maximum
    // 16375 = 0x3FF7; the immediate mode's 16 bits carry it too.
    EXPECT_EQ(FirstValueBytes(0x06, kLmsUnitsMm, 30000), (Bytes{0x30, 0x75}));
    EXPECT_EQ(FirstValueBytes(0x05, kLmsUnitsMm, 30000), (Bytes{0x30, 0x75}));
    EXPECT_EQ(FirstValueBytes(0x04, kLmsUnitsMm, 30000), (Bytes{0xF7, 0x3F}));
    EXPECT_EQ(FirstValueBytes(0x0F, kLmsUnitsMm, 30000), (Bytes{0x30, 0x75}));
    EXPECT_EQ(RecordedRange(0x7530, 0x06), 30000);
    // 32758 mm is the 32 m modes' longest range, 32759 their "above maximum".
    EXPECT_EQ(FirstValueBytes(0x06, kLmsUnitsMm, 32758), (Bytes{0xF6, 0x7F}));
    EXPECT_EQ(FirstValueBytes(0x06, kLmsUnitsMm, 40000), (Bytes{0xF7, 0x7F}));
}

TEST(LmsRangeModes, EightyMetresInCmAreA13BitRangeAndBeyondIsAboveMaximum) {
    EXPECT_EQ(FirstValueBytes(0x00, kLmsUnitsCm, 8000), (Bytes{0x40, 0x1F}));
    EXPECT_EQ(FirstValueBytes(0x00, kLmsUnitsCm, 8300), (Bytes{0xF7, 0x1F}));
}

TEST(LmsRangeModes, EveryNamedCodeLandsAtTheSameDistanceBelowEachModesTop) {
    const std::array<std::uint16_t, 6> codes{kScanAboveMaximum,     kScanChannelError,
                                             kScanLowSignalToNoise, kScanOverflow,
                                             kScanDazzled,          kScanNotValid};
    const std::array<std::uint16_t, 6> below_top{8, 5, 4, 2, 1, 0};
    const std::array<std::uint8_t, 8> modes{0x00, 0x01, 0x02, 0x03, 0x04, 0x05, 0x06, 0x0F};
    for (const std::uint8_t code : modes) {
        const LmsMeasuringMode& mode = *FindMeasuringMode(code);
        for (std::size_t i = 0; i < codes.size(); ++i) {
            const auto sent = EncodeRangeForMode(codes[i], mode);
            EXPECT_EQ(sent, mode.RangeMask() - below_top[i]) << int{code} << " " << i;
            EXPECT_EQ(RecordedRange(sent, code), 0) << int{code} << " " << i;
        }
    }
    // The 13-bit modes' codes are the reference's 8183, 8186, 8187, 8189, 8190, 8191.
    const LmsMeasuringMode& m8 = *FindMeasuringMode(0x00);
    EXPECT_EQ(EncodeRangeForMode(kScanAboveMaximum, m8), kLmsAboveMaximum);
    EXPECT_EQ(EncodeRangeForMode(kScanChannelError, m8), kLmsChannelError);
    EXPECT_EQ(EncodeRangeForMode(kScanLowSignalToNoise, m8), kLmsLowSignalToNoise);
    EXPECT_EQ(EncodeRangeForMode(kScanOverflow, m8), kLmsOverflow);
    EXPECT_EQ(EncodeRangeForMode(kScanDazzled, m8), kLmsDazzled);
    EXPECT_EQ(EncodeRangeForMode(kScanNotValid, m8), kLmsNotValid);
    // On the wire, byte for byte: not valid in 16 m mode 0x3FFF, overflow in 32 m 0x7FFD.
    EXPECT_EQ(FirstValueBytes(0x04, kLmsUnitsMm, kScanNotValid), (Bytes{0xFF, 0x3F}));
    EXPECT_EQ(FirstValueBytes(0x06, kLmsUnitsMm, kScanOverflow), (Bytes{0xFD, 0x7F}));
    EXPECT_EQ(FirstValueBytes(0x00, kLmsUnitsCm, kScanChannelError), (Bytes{0xFA, 0x1F}));
}

// Beam b reads 12 m + 25 mm * b (12.0 .. 14.5 m on a 100 / 1 deg unit).
class FarWallSource : public ScanSource {
  public:
    bool Measure(double t_s, const LmsVariant& variant, MeasuredScan& scan) override {
        scan.t_s = t_s;
        scan.values.resize(static_cast<std::size_t>(variant.BeamCount()));
        for (std::size_t b = 0; b < scan.values.size(); ++b)
            scan.values[b] = static_cast<std::uint16_t>(12000 + 25 * b);
        return true;
    }
};

// Logs 3 scans over loopback TCP with the logger asking for `measuring_mode` (nullopt: the
// unit's own, the emulator's 8 m start mode).
std::vector<std::uint16_t> LoggedRanges(std::optional<std::uint8_t> measuring_mode,
                                        std::uint8_t& logged_mode) {
    FarWallSource source;
    LmsEmulator emulator(source, {{LmsVariant{100, 100, true}}, LmsClockMode::kAccelerated});
    LmsLoggerConfig config;
    config.endpoint = LmsEndpoint::Tcp("127.0.0.1:" + std::to_string(emulator.StartTcp(0)));
    config.variant = LmsVariant{100, 100, true};
    config.anchor = LmsAnchor::AtRunTime(0.0);
    config.unwrap_by_arrival = false;
    config.measuring_mode = measuring_mode;
    LmsLogger logger(config);
    logged_mode = logger.Handshake().config.measuring_mode;
    std::vector<std::uint16_t> ranges;
    logger.Run(
        [&](const MeasuredScan& s, const LmsScanInfo& info) {
            for (const std::uint16_t v : s.values)
                ranges.push_back(RecordedRange(v, info.measuring_mode));
        },
        3, 5.0);
    emulator.Stop();
    return ranges;
}

TEST(LmsRangeModesEndToEnd, ALoggerSwitchingTo32mModeRecordsTwelveMetresAndMore) {
    std::uint8_t mode = 0xFF;
    const auto ranges = LoggedRanges(std::uint8_t{0x06}, mode);
    EXPECT_EQ(mode, 0x06);
    ASSERT_EQ(ranges.size(), 3u * 101u);
    for (std::size_t i = 0; i < ranges.size(); ++i)
        EXPECT_EQ(ranges[i], 12000 + 25 * (i % 101)) << i;
}

TEST(LmsRangeModesEndToEnd, InTheUnits8mStartModeTheSameWallIsNoReturn) {
    std::uint8_t mode = 0xFF;
    const auto ranges = LoggedRanges(std::nullopt, mode);
    EXPECT_EQ(mode, kLmsMeasuring8m80m);
    ASSERT_EQ(ranges.size(), 3u * 101u);
    for (const std::uint16_t r : ranges) EXPECT_EQ(r, 0);
}

}  // namespace range_modes_test
}  // namespace sistr::sensor
