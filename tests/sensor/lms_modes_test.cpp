// The measured-value modes and the configuration a driver sets, on the emulated device alone
// (bytes in, bytes out): each telegram byte for byte against its documented layout, the means
// against the sweeps they average, sub-range bounds, partial-scan offsets, refusals and the
// error request. Layouts: sicktoolbox SickLMS2xx.cc (_switchSickOperatingMode for the requests,
// _parseSickScanProfileB0/B6/B7/BF for the replies, _parseSickConfigProfile for 0x74) and the
// team's reference ("Requests and replies", "Measured values").
#include <gtest/gtest.h>

#include "lms_device_reply.hpp"
#include "sistr/core/error.hpp"
#include "sistr/sensor/lms_device.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"
#include "sistr/sensor/lms_mode_messages.hpp"
#include "sistr/sensor/lms_output_mode.hpp"

namespace sistr::sensor {
namespace modes_test {  // named: the unity build joins this file with other LMS tests

using Bytes = std::vector<std::uint8_t>;

using lms_test::Reply;

std::uint8_t ModeResult(LmsDevice& device, const Bytes& request) {
    const Bytes reply = Reply(device, request);
    return reply.size() == 3 && reply[0] == 0xA0 ? reply[1] : std::uint8_t{0xFF};
}

// The payload of a framed telegram (STX, ADDR, LEN lo hi | payload | CRC lo hi).
Bytes PayloadOf(const Bytes& telegram) { return {telegram.begin() + 4, telegram.end() - 2}; }

// Fields off: these tests look at the ranges alone (lms_flags_test.cpp checks the flag bits).
LmsDeviceConfig WithoutFields(LmsVariant variant = LmsDeviceConfig{}.variant) {
    LmsDeviceConfig config{variant};
    config.fields = {0.0, 0.0, 0.0};
    return config;
}

MeasuredScan Scan(std::size_t n, std::uint16_t value) { return {0.0, std::vector(n, value)}; }

TEST(LmsModeRequests, AreTheBytesSicktoolboxSends) {
    // _switchSickOperatingMode: 20 26 n; 20 27 start(u16) stop(u16); 20 28 n start stop; 20 2A.
    EXPECT_EQ(Encode(ModeChangeOf(MakeOutput(5, 0, 0, false))), (Bytes{0x20, 0x26, 0x05}));
    EXPECT_EQ(Encode(ModeChangeOf(MakeOutput(0, 1, 10, false))),
              (Bytes{0x20, 0x27, 0x01, 0x00, 0x0A, 0x00}));
    EXPECT_EQ(Encode(ModeChangeOf(MakeOutput(10, 300, 361, false))),
              (Bytes{0x20, 0x28, 0x0A, 0x2C, 0x01, 0x69, 0x01}));
    EXPECT_EQ(Encode(ModeChangeOf(MakeOutput(0, 0, 0, true))), (Bytes{0x20, 0x2A}));
    EXPECT_THROW(MakeOutput(5, 0, 0, true), Error);
}

TEST(LmsModeTelegrams, MeanValuesB6HaveTheSampleCountBeforeTheCountWord) {
    MeanValues m{10, {0, true, {0x0BB8, 0x1FF7}, 0x2A, 0x10}};
    // B6 | samples | count 0x4002 (2 values, mm) | 3000 | 8183 | index 0x2A | status 0x10
    const Bytes expected{0xB6, 0x0A, 0x02, 0x40, 0xB8, 0x0B, 0xF7, 0x1F, 0x2A, 0x10};
    EXPECT_EQ(Encode(m), expected);
    const auto d = DecodeMeanValues(expected);
    ASSERT_TRUE(d);
    EXPECT_EQ(d.value.samples, 10);
    EXPECT_EQ(d.value.block.values, (std::vector<std::uint16_t>{3000, 8183}));
    EXPECT_EQ(d.value.block.real_time_index, std::optional<std::uint8_t>{0x2A});
}

TEST(LmsModeTelegrams, SubRangeB7HasFirstAndLastBeforeTheCountWord) {
    SubRangeValues m{1, 2, {0, false, {0x0064, 0x00C8}, std::nullopt, 0x10}};
    // B7 | first 1 | last 2 | count 0x0002 (cm) | 100 | 200 | status
    const Bytes expected{0xB7, 0x01, 0x00, 0x02, 0x00, 0x02, 0x00, 0x64, 0x00, 0xC8, 0x00, 0x10};
    EXPECT_EQ(Encode(m), expected);
    ASSERT_TRUE(DecodeSubRangeValues(expected));
    // A count that disagrees with first..last is refused before any value is trusted.
    Bytes wrong = expected;
    wrong[3] = 0x03;
    EXPECT_FALSE(DecodeSubRangeValues(wrong));
}

TEST(LmsModeTelegrams, MeanSubRangeBFHasSamplesFirstLastThenTheCountWord) {
    MeanSubRangeValues m{4, 3, 3, {0, true, {0x01F4}, std::nullopt, 0x10}};
    const Bytes expected{0xBF, 0x04, 0x03, 0x00, 0x03, 0x00, 0x01, 0x40, 0xF4, 0x01, 0x10};
    EXPECT_EQ(Encode(m), expected);
    const auto d = DecodeMeanSubRangeValues(expected);
    ASSERT_TRUE(d);
    EXPECT_EQ(d.value.samples, 4);
    EXPECT_EQ(d.value.first, 3);
}

TEST(LmsDeviceModes, MeanValuesAreTheRoundedMeansOfTheScansMeasured) {
    LmsDevice device(WithoutFields());  // 180 / 0.5, mm
    ASSERT_EQ(ModeResult(device, {0x20, 0x26, 0x03}), kLmsModeOk);
    EXPECT_TRUE(device.Streaming());
    // Beam 0: 1000, 1001, 1003 -> 1001.33 -> 1001; beam 1: 2000, 2001, 2002 -> 2001; beam 2:
    // no return twice, 1500 once -> 1500 (the valid samples); beam 3 never returns -> 8183.
    const std::uint16_t b0[] = {1000, 1001, 1003};
    const std::uint16_t b1[] = {2000, 2001, 2002};
    const std::uint16_t b2[] = {kScanAboveMaximum, 1500, kScanAboveMaximum};
    std::optional<Bytes> telegram;
    for (int k = 0; k < 3; ++k) {
        MeasuredScan s = Scan(361, 4000);
        s.values[0] = b0[k];
        s.values[1] = b1[k];
        s.values[2] = b2[k];
        s.values[3] = kScanAboveMaximum;
        telegram = device.StreamTelegram(s, 2 * (k + 1));
        if (k < 2) {
            EXPECT_FALSE(telegram) << "a mean of 3 is sent after the third scan";
        }
    }
    ASSERT_TRUE(telegram);
    const auto d = DecodeMeanValues(PayloadOf(*telegram));
    ASSERT_TRUE(d);
    EXPECT_EQ(d.value.samples, 3);
    ASSERT_EQ(d.value.block.values.size(), 361u);
    EXPECT_EQ(d.value.block.values[0], 1001);
    EXPECT_EQ(d.value.block.values[1], 2001);
    EXPECT_EQ(d.value.block.values[2], 1500);
    EXPECT_EQ(d.value.block.values[3], kLmsAboveMaximum);
    EXPECT_EQ(d.value.block.values[4], 4000);
}

TEST(LmsDeviceModes, SubRangeSendsExactlyValuesFirstToLast) {
    LmsDevice device(WithoutFields());
    ASSERT_EQ(ModeResult(device, {0x20, 0x27, 0x05, 0x00, 0x07, 0x00}), kLmsModeOk);
    MeasuredScan s = Scan(361, 0);
    for (std::size_t i = 0; i < s.values.size(); ++i) s.values[i] = static_cast<std::uint16_t>(i);
    const auto telegram = device.StreamTelegram(s, 2);
    ASSERT_TRUE(telegram);
    const Bytes payload = PayloadOf(*telegram);
    // B7 | 05 00 | 07 00 | count 0x4003 | values 4, 5, 6 (value k is beam k - 1) | status
    EXPECT_EQ(payload, (Bytes{0xB7, 0x05, 0x00, 0x07, 0x00, 0x03, 0x40, 0x04, 0x00, 0x05, 0x00,
                              0x06, 0x00, 0x10}));
}

TEST(LmsDeviceModes, TheLastValueItselfIsASubRangeButOnePastItIsRefused) {
    LmsDevice device;
    EXPECT_EQ(ModeResult(device, {0x20, 0x27, 0x69, 0x01, 0x69, 0x01}), kLmsModeOk);  // 361
    EXPECT_EQ(ModeResult(device, {0x20, 0x25}), kLmsModeOk);
    EXPECT_EQ(ModeResult(device, {0x20, 0x27, 0x01, 0x00, 0x6A, 0x01}), kLmsModeFault);  // 362
    EXPECT_EQ(ModeResult(device, {0x20, 0x27, 0x00, 0x00, 0x05, 0x00}), kLmsModeFault);  // 0
    EXPECT_EQ(ModeResult(device, {0x20, 0x27, 0x06, 0x00, 0x05, 0x00}), kLmsModeFault);  // 6 > 5
    EXPECT_EQ(device.Mode(), kLmsModeOnRequest);  // a refusal leaves the mode as it was
}

TEST(LmsDeviceModes, SampleCountsOutside2To250AreRefusedAndTheDeviceKeepsServing) {
    LmsDevice device;
    EXPECT_EQ(ModeResult(device, {0x20, 0x26, 0x01}), kLmsModeFault);
    EXPECT_EQ(ModeResult(device, {0x20, 0x26, 0xFB}), kLmsModeFault);  // 251
    EXPECT_EQ(ModeResult(device, {0x20, 0x28, 0x00, 0x01, 0x00, 0x02, 0x00}), kLmsModeFault);
    EXPECT_EQ(ModeResult(device, {0x20, 0x26, 0x02}), kLmsModeOk);
    EXPECT_EQ(ModeResult(device, {0x20, 0x26, 0xFA}), kLmsModeOk);  // 250
    EXPECT_EQ(Reply(device, {0x31}).size(), kLmsStatusPayloadSize);
}

TEST(LmsDeviceModes, AnUnknownModeByteIsAFault) {
    LmsDevice device;
    EXPECT_EQ(ModeResult(device, {0x20, 0x2E}), kLmsModeFault);  // navigation: not emulated
}

TEST(LmsDeviceModes, PartialScansAtQuarterDegreeCarryFourOffsetsThatMergeIntoTheFullScan) {
    LmsDevice device(WithoutFields(LmsVariant{100, 25, true}));
    ASSERT_EQ(ModeResult(device, {0x20, 0x2A}), kLmsModeOk);
    EXPECT_EQ(device.SweepsPerMeasurement(), 1);
    MeasuredScan s = Scan(401, 0);
    for (std::size_t i = 0; i < s.values.size(); ++i)
        s.values[i] = static_cast<std::uint16_t>(1000 + i);
    std::vector<std::uint16_t> merged(401, 0);
    for (int sweep = 1; sweep <= 4; ++sweep) {
        const auto telegram = device.StreamTelegram(s, sweep);
        ASSERT_TRUE(telegram);
        const auto d = DecodeMeasuredValues(PayloadOf(*telegram));
        ASSERT_TRUE(d);
        // Sweep j (from 0) measures offset j * 0.25 deg: interlace index j, beams j, j+4, ...
        const int j = sweep - 1;
        EXPECT_EQ(d.value.interlace_index, j);
        EXPECT_EQ(d.value.values.size(), j == 0 ? 101u : 100u);
        // The count word's bits 11-12 hold the index (reference, "Measured values").
        const Bytes p = PayloadOf(*telegram);
        EXPECT_EQ((p[2] >> 3) & 0x3, j);
        for (std::size_t k = 0; k < d.value.values.size(); ++k)
            merged[static_cast<std::size_t>(j) + 4 * k] = d.value.values[k];
    }
    EXPECT_EQ(merged, s.values);
}

TEST(LmsDeviceModes, PartialScansAtHalfDegreeUseOffsets0And05Deg) {
    LmsDevice device;  // 180 / 0.5: two sweeps, interlace indices 0 and 2
    ASSERT_EQ(ModeResult(device, {0x20, 0x2A}), kLmsModeOk);
    const auto first = DecodeMeasuredValues(PayloadOf(*device.StreamTelegram(Scan(361, 7), 1)));
    const auto second = DecodeMeasuredValues(PayloadOf(*device.StreamTelegram(Scan(361, 7), 2)));
    EXPECT_EQ(first.value.interlace_index, 0);
    EXPECT_EQ(second.value.interlace_index, 2);
    EXPECT_EQ(first.value.values.size() + second.value.values.size(), 361u);
}

TEST(LmsDeviceConfig, MeasuringModesSetTheRangeBitsAndTheirSpecialCodes) {
    LmsDevice device;
    ASSERT_EQ(ModeResult(device, {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'}), kLmsModeOk);
    LmsConfig c = device.Config();
    c.measuring_mode = 0x06;  // 32 m, field A: 15 range bits
    c.availability = kLmsAvailabilityRealTimeIndices | kLmsAvailabilityDazzleNoEffect;
    c.units = kLmsUnitsCm;
    const auto written = DecodeConfigWriteReply(Reply(device, Encode(ConfigWrite{c})));
    ASSERT_TRUE(written);
    EXPECT_TRUE(written.value.accepted);
    // 0x74 reads back what was written, block C at offset 4, D at 5, E at 6.
    const Bytes read = Reply(device, {0x74});
    ASSERT_EQ(read.size(), 36u);
    EXPECT_EQ(read[1 + 4], 0x06);
    EXPECT_EQ(read[1 + 5], 0x06);
    EXPECT_EQ(read[1 + 6], kLmsUnitsCm);
    // The status reply's measuring mode (offset 102) and units (122) follow.
    const Bytes status = Reply(device, {0x31});
    EXPECT_EQ(status[102], 0x06);
    EXPECT_EQ(status[122], kLmsUnitsCm);
    // In 32 m mode "above maximum" is 32767 - 8 = 32759; ranges pass unchanged.
    ASSERT_EQ(ModeResult(device, {0x20, 0x24}), kLmsModeOk);
    MeasuredScan s = Scan(361, 450);
    s.values[0] = kScanAboveMaximum;
    const auto d = DecodeMeasuredValues(PayloadOf(*device.StreamTelegram(s, 2)));
    ASSERT_TRUE(d);
    EXPECT_EQ(d.value.values[0], 32759);
    EXPECT_EQ(d.value.values[1], 450);
    EXPECT_FALSE(d.value.millimetres);
    EXPECT_EQ(RecordedRange(d.value.values[0], 0x06), 0);
    EXPECT_EQ(RecordedRange(static_cast<std::uint16_t>(0x8000 | 450), 0x06), 450);
    EXPECT_EQ(RecordedRange(static_cast<std::uint16_t>(0x4000 | 9000), 0x04), 9000);  // 16 m
}

TEST(LmsDeviceConfig, AModeTheUnitDoesNotHaveIsRejectedAndNothingChanges) {
    LmsDevice device;
    ASSERT_EQ(ModeResult(device, {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'}), kLmsModeOk);
    LmsConfig c = device.Config();
    c.measuring_mode = 0x07;  // no such mode
    const auto written = DecodeConfigWriteReply(Reply(device, Encode(ConfigWrite{c})));
    ASSERT_TRUE(written);
    EXPECT_FALSE(written.value.accepted);
    EXPECT_EQ(written.value.config.measuring_mode, kLmsMeasuring8m80m);  // the unit's config
    EXPECT_EQ(device.Config().measuring_mode, kLmsMeasuring8m80m);
}

TEST(LmsDeviceConfig, AWriteWithoutThePasswordIsRefused) {
    LmsDevice device;
    EXPECT_EQ(ModeResult(device, {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'X'}),
              kLmsModeBadPassword);
    LmsConfig c = device.Config();
    c.availability = kLmsAvailabilityRealTimeIndices;
    const auto written = DecodeConfigWriteReply(Reply(device, Encode(ConfigWrite{c})));
    ASSERT_TRUE(written);
    EXPECT_FALSE(written.value.accepted);
    EXPECT_EQ(device.Config().availability, 0);
}

TEST(LmsDeviceErrors, TheErrorRequestReportsABadCrcAndARejectedModeOnce) {
    LmsDevice device;
    EXPECT_EQ(Reply(device, {0x32}), (Bytes{0xB2, 0x10}));  // none yet
    Bytes telegram = EncodeTelegram(kLmsDeviceAddress, Bytes{0x31});
    telegram.back() ^= 0x01;
    EXPECT_EQ(device.Receive(telegram).bytes, Bytes{kLmsNak});
    EXPECT_EQ(ModeResult(device, {0x20, 0x26, 0x01}), kLmsModeFault);
    // B2 | (type 01, bad CRC 01) | (type 01, mode rejected 02) | status
    EXPECT_EQ(Reply(device, {0x32}), (Bytes{0xB2, 0x01, 0x01, 0x01, 0x02, 0x10}));
    EXPECT_EQ(Reply(device, {0x32}), (Bytes{0xB2, 0x10}));
}

TEST(LmsDeviceStatus, ReportsTheMeasuredValueModeItStreamsIn) {
    LmsDevice device;
    ASSERT_EQ(ModeResult(device, {0x20, 0x28, 0x05, 0x01, 0x00, 0x0A, 0x00}), kLmsModeOk);
    const Bytes status = Reply(device, {0x31});
    ASSERT_EQ(status.size(), kLmsStatusPayloadSize);
    EXPECT_EQ(status[8], 0x28);  // sicktoolbox _getSickStatus: operating mode at offset 8
}

TEST(LmsOutputRates, SweepsPerTelegramFollowTheMode) {
    const LmsVariant half{180, 50, true};
    EXPECT_EQ(SweepsPerTelegram(MakeOutput(0, 0, 0, false), half), 2);
    EXPECT_EQ(SweepsPerTelegram(MakeOutput(10, 0, 0, false), half), 20);
    EXPECT_EQ(SweepsPerTelegram(MakeOutput(0, 0, 0, true), half), 1);
    EXPECT_EQ(SweepsPerTelegram(MakeOutput(4, 1, 10, false), {100, 25, true}), 16);
}

}  // namespace modes_test
}  // namespace sistr::sensor
