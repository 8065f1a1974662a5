// The measured-value outputs on request (0x36 mean values -> 0xB6, 0x37 sub-range -> 0xB7,
// 0x3F mean sub-range -> 0xBF; codes as the LMS2xx telegram listing's public quotations give
// them, lms_messages.hpp), byte for byte, from the scans the emulated unit measured last.
#include <gtest/gtest.h>

#include "lms_device_reply.hpp"
#include "sistr/core/error.hpp"
#include "sistr/sensor/lms_device.hpp"
#include "sistr/sensor/lms_mode_messages.hpp"
#include "sistr/sensor/lms_output_mode.hpp"

namespace sistr::sensor {
namespace on_request_test {  // named: the unity build joins this file with other LMS tests

using Bytes = std::vector<std::uint8_t>;

using lms_test::ReplyOrNak;  // ACK and the reply's payload; {0x15} for a NAK

// A 100 / 1 deg unit (101 values, mm, no real-time index) that measured scans whose every
// value is 4000, 4001, ..., 4000 + k - 1 (oldest first; beyond every field, so no flag bits).
LmsDevice& Measured(LmsDevice& device, int k) {
    for (int i = 0; i < k; ++i) {
        device.SetLatestScan(
            {0.0, std::vector<std::uint16_t>(101, static_cast<std::uint16_t>(4000 + i))},
            static_cast<std::uint8_t>(i));
    }
    return device;
}

TEST(LmsOnRequest, TheRequestsAreTheStreamModesParametersBehindTheirOwnCodes) {
    EXPECT_EQ(EncodeOnRequest(MakeOutput(5, 0, 0, false)), (Bytes{0x36, 0x05}));
    EXPECT_EQ(EncodeOnRequest(MakeOutput(0, 1, 10, false)), (Bytes{0x37, 0x01, 0x00, 0x0A, 0x00}));
    EXPECT_EQ(EncodeOnRequest(MakeOutput(10, 300, 361, false)),
              (Bytes{0x3F, 0x0A, 0x2C, 0x01, 0x69, 0x01}));
    EXPECT_THROW(EncodeOnRequest(MakeOutput(0, 0, 0, true)), Error);
    EXPECT_THROW(EncodeOnRequest(MakeOutput(0, 0, 0, false)), Error);
}

TEST(LmsOnRequest, AMeanOfFourIsTheMeanOfTheFourNewestScansInB6) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Measured(device, 10);  // the newest four: 4006..4009, mean 4007.5 rounded half up 4008
    const Bytes reply = ReplyOrNak(device, {0x36, 0x04});
    ASSERT_EQ(reply.size(), 1u + 1u + 2u + 2u * 101u + 1u);
    // B6 | samples 4 | count 0x4065 (101 values, mm) | 4008 = A8 0F ... | status 0x10
    EXPECT_EQ(Bytes(reply.begin(), reply.begin() + 6), (Bytes{0xB6, 0x04, 0x65, 0x40, 0xA8, 0x0F}));
    EXPECT_EQ(reply.back(), 0x10);
    EXPECT_EQ(device.Mode(), kLmsModeOnRequest);  // the request changes no mode
}

TEST(LmsOnRequest, AMeanBeforeEnoughScansSaysHowManyItAveraged) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Measured(device, 3);  // 4000, 4001, 4002: mean 4001
    const Bytes reply = ReplyOrNak(device, {0x36, 0x0A});
    EXPECT_EQ(Bytes(reply.begin(), reply.begin() + 6), (Bytes{0xB6, 0x03, 0x65, 0x40, 0xA1, 0x0F}));
}

TEST(LmsOnRequest, ASubRangeIsValuesFirstToLastOfTheNewestScanInB7) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Measured(device, 2);                                                     // newest: 4001 = A1 0F
    const Bytes reply = ReplyOrNak(device, {0x37, 0x63, 0x00, 0x65, 0x00});  // values 99..101
    // B7 | first 99 | last 101 | count 0x4003 | 3 x 4001 | status
    EXPECT_EQ(reply, (Bytes{0xB7, 0x63, 0x00, 0x65, 0x00, 0x03, 0x40, 0xA1, 0x0F, 0xA1, 0x0F, 0xA1,
                            0x0F, 0x10}));
}

TEST(LmsOnRequest, AMeanSubRangeIsBFWithSamplesFirstLastThenTheCountWord) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Measured(device, 5);  // newest two: 4003, 4004: mean 4003.5 -> 4004 = A4 0F
    const Bytes reply = ReplyOrNak(device, {0x3F, 0x02, 0x01, 0x00, 0x02, 0x00});
    EXPECT_EQ(reply, (Bytes{0xBF, 0x02, 0x01, 0x00, 0x02, 0x00, 0x02, 0x40, 0xA4, 0x0F, 0xA4, 0x0F,
                            0x10}));
}

TEST(LmsOnRequest, BeforeAnyScanEveryValueIsNotValid) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    const Bytes reply = ReplyOrNak(device, {0x37, 0x01, 0x00, 0x01, 0x00});
    EXPECT_EQ(reply, (Bytes{0xB7, 0x01, 0x00, 0x01, 0x00, 0x01, 0x40, 0xFF, 0x1F, 0x10}));
}

TEST(LmsOnRequest, ARangeTheUnitDoesNotHaveIsNakedNotedForTheErrorRequestAndServingGoesOn) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Measured(device, 2);
    EXPECT_EQ(ReplyOrNak(device, {0x36, 0x01}), Bytes{kLmsNak});                          // n < 2
    EXPECT_EQ(ReplyOrNak(device, {0x37, 0x01, 0x00, 0x66, 0x00}), Bytes{kLmsNak});        // 102
    EXPECT_EQ(ReplyOrNak(device, {0x3F, 0xFB, 0x01, 0x00, 0x01, 0x00}), Bytes{kLmsNak});  // 251
    EXPECT_EQ(ReplyOrNak(device, {0x36}), Bytes{kLmsNak});  // no sample count
    // 0x32: three refusals noted (type 01, number 04), the malformed one is only a NAK.
    EXPECT_EQ(ReplyOrNak(device, {0x32}), (Bytes{0xB2, 0x01, 0x04, 0x01, 0x04, 0x01, 0x04, 0x10}));
    EXPECT_EQ(ReplyOrNak(device, {0x36, 0x02})[0], 0xB6);
}

TEST(LmsOnRequest, ThirtyZeroOneStillAnswersAllValuesAndOtherThirtyModesAreNaked) {
    LmsDevice device(LmsDeviceConfig{LmsVariant{100, 100, true}});
    Measured(device, 1);
    const Bytes all = ReplyOrNak(device, {0x30, 0x01});
    EXPECT_EQ(Bytes(all.begin(), all.begin() + 5), (Bytes{0xB0, 0x65, 0x40, 0xA0, 0x0F}));
    EXPECT_EQ(ReplyOrNak(device, {0x30, 0x04}), Bytes{kLmsNak});
}

}  // namespace on_request_test
}  // namespace sistr::sensor
