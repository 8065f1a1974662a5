// The LMS CRC-16 and the frame against the captured telegrams of the team's LMS200 protocol
// notes ("CRC-16" and "Measured values"), copied here as test vectors.
#include "sistr/sensor/lms_crc.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "sistr/core/error.hpp"
#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_telegram.hpp"

namespace sistr::sensor {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct CrcVector {
    const char* what;
    Bytes telegram;  // complete, CRC included
};

const CrcVector kVectors[] = {
    {"continuous output of all values", {0x02, 0x00, 0x02, 0x00, 0x20, 0x24, 0x34, 0x08}},
    {"stop continuous output", {0x02, 0x00, 0x02, 0x00, 0x20, 0x25, 0x35, 0x08}},
    {"9600 baud", {0x02, 0x00, 0x02, 0x00, 0x20, 0x42, 0x52, 0x08}},
    {"one scan", {0x02, 0x00, 0x02, 0x00, 0x30, 0x01, 0x31, 0x18}},
    {"status", {0x02, 0x00, 0x01, 0x00, 0x31, 0x15, 0x12}},
    {"variant 180/0.5", {0x02, 0x00, 0x05, 0x00, 0x3B, 0xB4, 0x00, 0x32, 0x00, 0x3B, 0x1F}},
};

TEST(LmsCrc, MatchesEveryReferenceTestVector) {
    for (const auto& v : kVectors) {
        const std::span<const std::uint8_t> body(v.telegram.data(), v.telegram.size() - 2);
        const std::uint16_t expected = static_cast<std::uint16_t>(
            v.telegram[v.telegram.size() - 2] | (v.telegram.back() << 8));
        EXPECT_EQ(LmsCrc16(body), expected) << v.what;
    }
}

TEST(LmsTelegram, EncodesTheReferencePayloadsToTheCapturedBytes) {
    for (const auto& v : kVectors) {
        const std::span<const std::uint8_t> payload(v.telegram.data() + 4, v.telegram.size() - 6);
        EXPECT_EQ(EncodeTelegram(kLmsDeviceAddress, payload), v.telegram) << v.what;
    }
}

TEST(LmsTelegram, DecodesTheCapturedAckAndModeReply) {
    const Bytes captured{0x06, 0x02, 0x80, 0x03, 0x00, 0xA0, 0x00, 0x10, 0x16, 0x0A};
    ASSERT_EQ(captured[0], kLmsAck);
    const FrameResult frame = DecodeTelegram(std::span(captured).subspan(1), kLmsHostAddress);
    ASSERT_EQ(frame.status, FrameStatus::kOk);
    EXPECT_EQ(frame.size, 9u);
    const auto reply = DecodeModeReply(frame.payload);
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply.value.result, kLmsModeOk);
    EXPECT_EQ(reply.value.status, 0x10);
}

TEST(LmsTelegram, DecodesTheCapturedVariantRequest) {
    const FrameResult frame = DecodeTelegram(kVectors[5].telegram, kLmsDeviceAddress);
    ASSERT_EQ(frame.status, FrameStatus::kOk);
    const auto request = DecodeVariantRequest(frame.payload);
    ASSERT_TRUE(request);
    EXPECT_EQ(request.value.angle_deg, 180);
    EXPECT_EQ(request.value.resolution_cdeg, 50);
}

TEST(LmsTelegram, Reads361MillimetreValuesFromTheCapturedCountWord) {
    // 02 80 D6 02 B0 69 41: LEN 726 = 1 + 2 + 722 + 1, count 0x4169.
    MeasuredValues values;
    values.values.assign(361, 1234);
    const Bytes telegram = EncodeTelegram(kLmsHostAddress, Encode(values));
    const Bytes captured_head{0x02, 0x80, 0xD6, 0x02, 0xB0, 0x69, 0x41};
    EXPECT_TRUE(std::equal(captured_head.begin(), captured_head.end(), telegram.begin()));
    EXPECT_EQ(telegram.size(), 726u + 6u);
}

TEST(LmsTelegram, ReportsEachMalformedFrameAsItsOwnStatus) {
    Bytes good = kVectors[0].telegram;
    EXPECT_EQ(DecodeTelegram(std::span(good).first(5), kLmsDeviceAddress).status,
              FrameStatus::kNeedMore);
    EXPECT_EQ(DecodeTelegram(good, kLmsHostAddress).status, FrameStatus::kBadAddress);
    Bytes no_stx = good;
    no_stx[0] = 0x03;
    EXPECT_EQ(DecodeTelegram(no_stx, kLmsDeviceAddress).status, FrameStatus::kNotStx);
    Bytes flipped = good;
    flipped[5] ^= 0x01;
    EXPECT_EQ(DecodeTelegram(flipped, kLmsDeviceAddress).status, FrameStatus::kBadCrc);
    const Bytes oversize{0x02, 0x00, 0x2D, 0x03};  // LEN 813
    EXPECT_EQ(DecodeTelegram(oversize, kLmsDeviceAddress).status, FrameStatus::kBadLength);
    const Bytes empty{0x02, 0x00, 0x00, 0x00};
    EXPECT_EQ(DecodeTelegram(empty, kLmsDeviceAddress).status, FrameStatus::kBadLength);
    const Bytes largest_header{0x02, 0x00, 0x2C, 0x03};  // LEN 812: waits for the rest
    EXPECT_EQ(DecodeTelegram(largest_header, kLmsDeviceAddress).status, FrameStatus::kNeedMore);
}

TEST(LmsTelegram, RefusesToEncodeAnEmptyOrOversizePayload) {
    EXPECT_THROW(EncodeTelegram(kLmsDeviceAddress, Bytes{}), Error);
    EXPECT_THROW(EncodeTelegram(kLmsDeviceAddress, Bytes(813, 0)), Error);
    EXPECT_EQ(EncodeTelegram(kLmsDeviceAddress, Bytes(812, 0)).size(), 818u);
}

TEST(LmsValues, RecordsSpecialCodesAsNoReturnAndDropsTheFlags) {
    EXPECT_EQ(RecordedRange(2000), 2000);
    EXPECT_EQ(RecordedRange(2000 | kLmsFlagFieldA | kLmsFlagDazzle), 2000);
    EXPECT_EQ(RecordedRange(8182), 8182);
    for (const std::uint16_t special : {kLmsAboveMaximum, kLmsChannelError, kLmsLowSignalToNoise,
                                        kLmsOverflow, kLmsDazzled, kLmsNotValid}) {
        EXPECT_EQ(RecordedRange(special), 0) << special;
        EXPECT_EQ(RecordedRange(static_cast<std::uint16_t>(special | kLmsFlagFieldB)), 0)
            << special;
    }
}

}  // namespace
}  // namespace sistr::sensor
