// The flag bits beside each measured value, byte for byte, in every measuring mode that carries
// fields or dazzle (bit positions: sicktoolbox _extractSickMeasurementValues; 0x00's also the
// reference's "Measured values"), by the emulator's rule (lms_field_flags.hpp: fields are
// circles of 1, 2 and 3 m around the unit, dazzle is the 8190 code while dazzle is evaluated);
// and the 80 m range, which is the 8 m / 80 m modes' 13 range bits in cm.
#include <gtest/gtest.h>

#include "lms_device_reply.hpp"
#include "sistr/sensor/lms_device.hpp"
#include "sistr/sensor/lms_field_flags.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"

namespace sistr::sensor {
namespace flags_test {  // named: the unity build joins this file with other LMS tests

using Bytes = std::vector<std::uint8_t>;

using lms_test::Reply;

// A 100 / 1 deg unit (101 values) configured to `measuring_mode`, `units`, `availability`.
void Configure(LmsDevice& device, std::uint8_t measuring_mode, std::uint8_t units,
               std::uint8_t availability = 0) {
    ASSERT_EQ(Reply(device, {0x20, 0x00, 'S', 'I', 'C', 'K', '_', 'L', 'M', 'S'}),
              (Bytes{0xA0, 0x00, 0x10}));
    LmsConfig c = device.Config();
    c.measuring_mode = measuring_mode;
    c.units = units;
    c.availability = availability;
    const auto written = DecodeConfigWriteReply(Reply(device, Encode(ConfigWrite{c})));
    ASSERT_TRUE(written && written.value.accepted);
    ASSERT_EQ(Reply(device, {0x20, 0x24}), (Bytes{0xA0, 0x00, 0x10}));
}

// The first five values' bytes of the 0xB0 telegram for a scan whose first five values are
// 0.5 m, 1.5 m, 2.5 m (in `unit`s per metre), dazzled (8190) and above maximum (8183).
Bytes FirstFiveValues(std::uint8_t measuring_mode, std::uint8_t units, std::uint8_t avail = 0) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Configure(device, measuring_mode, units, avail);
    const std::uint16_t per_m = units == kLmsUnitsMm ? 1000 : 100;
    MeasuredScan scan{0.0, std::vector<std::uint16_t>(101, 7000)};
    scan.values[0] = static_cast<std::uint16_t>(per_m / 2);
    scan.values[1] = static_cast<std::uint16_t>(per_m * 3 / 2);
    scan.values[2] = static_cast<std::uint16_t>(per_m * 5 / 2);
    scan.values[3] = kScanDazzled;
    scan.values[4] = kScanAboveMaximum;
    const auto telegram = device.StreamTelegram(scan, 1);
    // STX ADDR LEN LEN | B0 count count | values...
    return {telegram->begin() + 7, telegram->begin() + 17};
}

TEST(LmsFlagBits, Mode00SetsFieldAAtBit13FieldBAt14AndDazzleAt15) {
    // 500 | A | B = 0x61F4; 1500 | B = 0x45DC; 2500 = 0x09C4; 8190 | dazzle = 0x9FFE; 0x1FF7.
    EXPECT_EQ(FirstFiveValues(0x00, kLmsUnitsMm),
              (Bytes{0xF4, 0x61, 0xDC, 0x45, 0xC4, 0x09, 0xFE, 0x9F, 0xF7, 0x1F}));
}

TEST(LmsFlagBits, DazzleWithoutEffectLeavesTheDazzleBitClear) {
    // Availability 0x04 (sicktoolbox SICK_FLAG_AVAILABILITY_DAZZLE_NO_EFFECT): fields still set.
    EXPECT_EQ(FirstFiveValues(0x00, kLmsUnitsMm, kLmsAvailabilityDazzleNoEffect),
              (Bytes{0xF4, 0x61, 0xDC, 0x45, 0xC4, 0x09, 0xFE, 0x1F, 0xF7, 0x1F}));
}

TEST(LmsFlagBits, Mode02SetsFieldCAtBit15WhereMode00HasDazzle) {
    // 2500 mm lies in field C (3 m): 0x89C4; the dazzle code carries no flag in this mode.
    EXPECT_EQ(FirstFiveValues(0x02, kLmsUnitsMm),
              (Bytes{0xF4, 0xE1, 0xDC, 0xC5, 0xC4, 0x89, 0xFE, 0x1F, 0xF7, 0x1F}));
}

TEST(LmsFlagBits, Mode04Has14RangeBitsWithFieldAAtBit14AndFieldBAt15) {
    // 500 | A | B = 0xC1F4; 1500 | B = 0x85DC; dazzle code moved to 16382 = 0x3FFE; above
    // maximum 16375 = 0x3FF7.
    EXPECT_EQ(FirstFiveValues(0x04, kLmsUnitsMm),
              (Bytes{0xF4, 0xC1, 0xDC, 0x85, 0xC4, 0x09, 0xFE, 0x3F, 0xF7, 0x3F}));
}

TEST(LmsFlagBits, Mode06Has15RangeBitsWithFieldAAtBit15) {
    EXPECT_EQ(FirstFiveValues(0x06, kLmsUnitsMm),
              (Bytes{0xF4, 0x81, 0xDC, 0x05, 0xC4, 0x09, 0xFE, 0x7F, 0xF7, 0x7F}));
}

TEST(LmsFlagBits, ReflectorAndImmediateModesCarryNoFieldBits) {
    EXPECT_EQ(FirstFiveValues(0x01, kLmsUnitsMm),
              (Bytes{0xF4, 0x01, 0xDC, 0x05, 0xC4, 0x09, 0xFE, 0x1F, 0xF7, 0x1F}));
    EXPECT_EQ(FirstFiveValues(0x0F, kLmsUnitsMm),
              (Bytes{0xF4, 0x01, 0xDC, 0x05, 0xC4, 0x09, 0xFE, 0xFF, 0xF7, 0xFF}));
}

TEST(LmsFlagBits, FieldsAreMetresWhateverTheUnits) {
    // In cm: 50 | A | B = 0x6032, 150 | B = 0x4096, 250 = 0x00FA.
    EXPECT_EQ(FirstFiveValues(0x00, kLmsUnitsCm),
              (Bytes{0x32, 0x60, 0x96, 0x40, 0xFA, 0x00, 0xFE, 0x9F, 0xF7, 0x1F}));
}

TEST(LmsFlagBits, TheRecordedRangeDropsEveryFlag) {
    EXPECT_EQ(RecordedRange(0x61F4, 0x00), 500);
    EXPECT_EQ(RecordedRange(0xC1F4, 0x04), 500);
    EXPECT_EQ(RecordedRange(0x81F4, 0x06), 500);
    EXPECT_EQ(RecordedRange(0x9FFE, 0x00), 0);  // dazzled: no return
}

TEST(LmsEightyMetreRange, IsThe8m80mModeIn_cm_75mSentAs7500WithTheCmCountWord) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Configure(device, 0x00, kLmsUnitsCm);
    MeasuredScan scan{0.0, std::vector<std::uint16_t>(101, 7500)};  // 75 m in cm
    scan.values[1] = 8182;                                          // 81.82 m, the longest
    const auto telegram = device.StreamTelegram(scan, 1);
    const auto d = DecodeMeasuredValues(Bytes(telegram->begin() + 4, telegram->end() - 2));
    ASSERT_TRUE(d);
    EXPECT_FALSE(d.value.millimetres);  // count word bits 14-15 = 00: cm
    EXPECT_EQ(d.value.values[0], 7500);
    EXPECT_EQ(d.value.values[1], 8182);
    EXPECT_EQ(RecordedRange(d.value.values[0], 0x00) * 0.01, 75.0);
}

}  // namespace flags_test
}  // namespace sistr::sensor
