// The emulated LMS200's state machine: bytes in, bytes out.
#include "sistr/sensor/lms_device.hpp"

#include <gtest/gtest.h>

namespace sistr::sensor {
namespace {

using Bytes = std::vector<std::uint8_t>;

struct Answer {
    std::vector<LmsEvent> events;
    int baud_after = 0;
};

Answer Ask(LmsDevice& device, const Bytes& payload) {
    const LmsDeviceOutput out = device.Receive(EncodeTelegram(kLmsDeviceAddress, payload));
    LmsStreamDecoder decoder;
    decoder.Feed(out.bytes);
    Answer answer{{}, out.baud_after};
    LmsEvent event;
    while (decoder.Next(event)) answer.events.push_back(event);
    EXPECT_EQ(decoder.Counters().garbage_bytes, 0u);
    return answer;
}

// The payload of an ACKed reply, or an empty vector.
Bytes Reply(LmsDevice& device, const Bytes& payload) {
    const Answer a = Ask(device, payload);
    if (a.events.size() != 2 || a.events[0].kind != LmsEventKind::kAck) return {};
    return a.events[1].payload;
}

TEST(LmsDevice, AnswersAnUnknownCommandWithNakOnly) {
    LmsDevice device;
    const Answer a = Ask(device, {0x99, 0x01});
    ASSERT_EQ(a.events.size(), 1u);
    EXPECT_EQ(a.events[0].kind, LmsEventKind::kNak);
    EXPECT_EQ(device.Counters().naks, 1u);
}

TEST(LmsDevice, AnswersARequestWithABadCrcWithNak) {
    LmsDevice device;
    Bytes telegram = EncodeTelegram(kLmsDeviceAddress, Encode(StatusRequest{}));
    telegram.back() ^= 0x40;
    const LmsDeviceOutput out = device.Receive(telegram);
    EXPECT_EQ(out.bytes, Bytes{kLmsNak});
}

TEST(LmsDevice, EntersInstallationModeOnlyWithThePassword) {
    LmsDevice device;
    const auto wrong =
        DecodeModeReply(Reply(device, Encode(ModeChange{kLmsModeInstallation, "SICK_LMX", {}})));
    ASSERT_TRUE(wrong);
    EXPECT_EQ(wrong.value.result, kLmsModeBadPassword);
    EXPECT_EQ(device.Mode(), kLmsModeOnRequest);
    const auto right =
        DecodeModeReply(Reply(device, Encode(ModeChange{kLmsModeInstallation, "SICK_LMS", {}})));
    ASSERT_TRUE(right);
    EXPECT_EQ(right.value.result, kLmsModeOk);
    EXPECT_EQ(device.Mode(), kLmsModeInstallation);
}

TEST(LmsDevice, WritesTheConfigurationInInstallationModeOnly) {
    LmsDevice device;
    LmsConfig wanted = device.Config();
    wanted.units = kLmsUnitsCm;
    wanted.availability = kLmsAvailabilityRealTimeIndices;
    const auto refused = DecodeConfigWriteReply(Reply(device, Encode(ConfigWrite{wanted})));
    ASSERT_TRUE(refused);
    EXPECT_FALSE(refused.value.accepted);
    EXPECT_TRUE(device.Variant().millimetres);

    Reply(device, Encode(ModeChange{kLmsModeInstallation, "SICK_LMS", {}}));
    const auto accepted = DecodeConfigWriteReply(Reply(device, Encode(ConfigWrite{wanted})));
    ASSERT_TRUE(accepted);
    EXPECT_TRUE(accepted.value.accepted);
    EXPECT_EQ(accepted.value.config, wanted);
    EXPECT_FALSE(device.Variant().millimetres);
    EXPECT_TRUE(device.SendsRealTimeIndex());
    const auto read = DecodeConfigReply(Reply(device, Encode(ConfigRead{})));
    ASSERT_TRUE(read);
    EXPECT_EQ(read.value.config, wanted);
}

TEST(LmsDevice, SwitchesBaudAfterTheReplyAtTheOldRate) {
    LmsDevice device;
    EXPECT_EQ(device.Baud(), 9600);
    const Answer a = Ask(device, Encode(ModeChange{kLmsModeBaud38400, "", {}}));
    EXPECT_EQ(a.baud_after, 38400);
    ASSERT_EQ(a.events.size(), 2u);
    EXPECT_EQ(DecodeModeReply(a.events[1].payload).value.result, kLmsModeOk);
    // The caller (the emulator's line) applies the switch once the reply is out.
    EXPECT_EQ(device.Baud(), 9600);
    device.SetLineBaud(a.baud_after);
    EXPECT_EQ(device.Baud(), 38400);
}

TEST(LmsDevice, AcceptsTheFiveVariantsAndRefusesOthers) {
    LmsDevice device;
    for (const auto& [angle, res] :
         {std::pair{100, 25}, {100, 50}, {100, 100}, {180, 50}, {180, 100}}) {
        const auto r = DecodeVariantReply(
            Reply(device, Encode(VariantRequest{static_cast<std::uint16_t>(angle),
                                                static_cast<std::uint16_t>(res)})));
        ASSERT_TRUE(r);
        EXPECT_TRUE(r.value.accepted) << angle << "/" << res;
        EXPECT_EQ(device.Variant().BeamCount(), angle * 100 / res + 1);
    }
    const auto bad = DecodeVariantReply(Reply(device, Encode(VariantRequest{180, 25})));
    ASSERT_TRUE(bad);
    EXPECT_FALSE(bad.value.accepted);
    EXPECT_EQ(bad.value.angle_deg, 180);
    EXPECT_EQ(bad.value.resolution_cdeg, 100);
}

TEST(LmsDevice, ReportsTypeStatusAndStreamsAfterTheContinuousModeChange) {
    LmsDevice device;
    EXPECT_EQ(DecodeTypeReply(Reply(device, Encode(TypeRequest{}))).value.type, "LMS200;30106");
    const auto status = DecodeStatusReply(Reply(device, Encode(StatusRequest{})));
    ASSERT_TRUE(status);
    EXPECT_EQ(status.value.angle_deg, 180);
    EXPECT_EQ(status.value.resolution_cdeg, 50);
    EXPECT_EQ(status.value.operating_mode, kLmsModeOnRequest);
    EXPECT_FALSE(device.Streaming());
    Reply(device, Encode(ModeChange{kLmsModeContinuous, "", {}}));
    EXPECT_TRUE(device.Streaming());
}

TEST(LmsDevice, AnswersAScanRequestWithTheLatestScan) {
    LmsDevice device;
    MeasuredScan scan;
    scan.values.assign(361, 0);
    scan.values[180] = 2000;
    device.SetLatestScan(scan, 7);
    const auto values = DecodeMeasuredValues(Reply(device, Encode(ScanRequest{})));
    ASSERT_TRUE(values);
    EXPECT_EQ(values.value.values.size(), 361u);
    EXPECT_EQ(values.value.values[180], 2000);
    EXPECT_FALSE(values.value.real_time_index.has_value());  // not configured at power-on
}

}  // namespace
}  // namespace sistr::sensor
