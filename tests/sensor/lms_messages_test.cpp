// Encode/decode round trips of every LMS telegram type, and the typed errors of malformed ones.
#include "sistr/sensor/lms_messages.hpp"

#include <gtest/gtest.h>

#include "sistr/sensor/lms_telegram.hpp"

namespace sistr::sensor {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Through the frame and back: what arrives is what a decoder sees.
Bytes OverTheWire(const Bytes& payload) {
    const Bytes telegram = EncodeTelegram(kLmsHostAddress, payload);
    const FrameResult frame = DecodeTelegram(telegram, kLmsHostAddress);
    EXPECT_EQ(frame.status, FrameStatus::kOk);
    return Bytes(frame.payload.begin(), frame.payload.end());
}

TEST(LmsMessages, ModeChangesRoundTripWithPasswordAndParameters) {
    const auto install =
        DecodeModeChange(OverTheWire(Encode(ModeChange{kLmsModeInstallation, "SICK_LMS", {}})));
    ASSERT_TRUE(install);
    EXPECT_EQ(install.value.mode, kLmsModeInstallation);
    EXPECT_EQ(install.value.password, "SICK_LMS");
    const auto sub =
        DecodeModeChange(OverTheWire(Encode(ModeChange{kLmsModeSubRange, "", {1, 0, 100, 0}})));
    ASSERT_TRUE(sub);
    EXPECT_EQ(sub.value.parameters, (Bytes{1, 0, 100, 0}));
    const auto baud = DecodeModeChange(OverTheWire(Encode(ModeChange{kLmsModeBaud38400, "", {}})));
    ASSERT_TRUE(baud);
    EXPECT_EQ(BaudOfMode(baud.value.mode), 38400);
    const auto reply = DecodeModeReply(OverTheWire(Encode(ModeReply{kLmsModeBadPassword, 0x10})));
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply.value.result, kLmsModeBadPassword);
}

TEST(LmsMessages, BaudModeBytesMapToTheFourRates) {
    EXPECT_EQ(ModeOfBaud(9600), 0x42);
    EXPECT_EQ(ModeOfBaud(19200), 0x41);
    EXPECT_EQ(ModeOfBaud(38400), 0x40);
    EXPECT_EQ(ModeOfBaud(500000), 0x48);
    EXPECT_EQ(BaudOfMode(kLmsModeContinuous), 0);
}

TEST(LmsMessages, StatusTypeAndVariantRoundTrip) {
    StatusReply status;
    status.operating_mode = kLmsModeContinuous;
    status.angle_deg = 100;
    status.resolution_cdeg = 25;
    status.units = kLmsUnitsCm;
    const auto s = DecodeStatusReply(OverTheWire(Encode(status)));
    ASSERT_TRUE(s);
    EXPECT_EQ(s.value.operating_mode, kLmsModeContinuous);
    EXPECT_EQ(s.value.angle_deg, 100);
    EXPECT_EQ(s.value.resolution_cdeg, 25);
    EXPECT_EQ(s.value.units, kLmsUnitsCm);
    EXPECT_EQ(Encode(status).size(), 152u);

    const auto t = DecodeTypeReply(OverTheWire(Encode(TypeReply{"LMS200;30106", 0x10})));
    ASSERT_TRUE(t);
    EXPECT_EQ(t.value.type, "LMS200;30106");

    const auto vr = DecodeVariantRequest(OverTheWire(Encode(VariantRequest{100, 25})));
    ASSERT_TRUE(vr);
    EXPECT_EQ(vr.value.angle_deg, 100);
    EXPECT_EQ(vr.value.resolution_cdeg, 25);
    const auto v = DecodeVariantReply(OverTheWire(Encode(VariantReply{false, 180, 100, 0x10})));
    ASSERT_TRUE(v);
    EXPECT_FALSE(v.value.accepted);
    EXPECT_EQ(v.value.resolution_cdeg, 100);

    const auto e = DecodeErrorReply(OverTheWire(Encode(ErrorReply{{0x02, 0x07}, 0x10})));
    ASSERT_TRUE(e);
    EXPECT_EQ(e.value.errors, (Bytes{0x02, 0x07}));
}

TEST(LmsMessages, ConfigurationBlockKeepsEveryFieldInTheDriversLayout) {
    LmsConfig c;
    c.blanking = 0x1234;
    c.availability = kLmsAvailabilityRealTimeIndices;
    c.units = kLmsUnitsCm;
    c.contours[14] = 0x55;
    c.dazzling_multiple_evaluation = 0xBEEF;
    const Bytes write = Encode(ConfigWrite{c});
    ASSERT_EQ(write.size(), 35u);  // sicktoolbox _setSickConfig: BuildMessage(..., 35)
    EXPECT_EQ(write[5], kLmsAvailabilityRealTimeIndices);  // block C at payload[5]
    EXPECT_EQ(write[7], kLmsUnitsCm);                      // block E at payload[7]
    EXPECT_EQ(write[33], 0xEF);                            // block A4 at payload[33], low first
    const auto w = DecodeConfigWrite(OverTheWire(write));
    ASSERT_TRUE(w);
    EXPECT_EQ(w.value.config, c);
    const auto r = DecodeConfigReply(OverTheWire(Encode(ConfigReply{c, 0x10})));
    ASSERT_TRUE(r);
    EXPECT_EQ(r.value.config, c);
    const auto wr = DecodeConfigWriteReply(OverTheWire(Encode(ConfigWriteReply{true, c, 0x10})));
    ASSERT_TRUE(wr);
    EXPECT_TRUE(wr.value.accepted);
    EXPECT_EQ(wr.value.config, c);
}

TEST(LmsMessages, MeasuredValuesCarryCountWordFlagsAndOptionalRealTimeIndex) {
    MeasuredValues m;
    m.interlace_index = 2;
    m.millimetres = false;
    m.values = {100, static_cast<std::uint16_t>(200 | kLmsFlagFieldA), kLmsAboveMaximum,
                kLmsDazzled};
    m.real_time_index = 0xAB;
    m.status = 0x10;
    const Bytes payload = Encode(m);
    ASSERT_EQ(payload.size(), 1u + 2u + 8u + 1u + 1u);
    EXPECT_EQ(payload[1] | (payload[2] << 8), 4 | (2 << 11));  // cm: bits 14-15 = 00
    const auto d = DecodeMeasuredValues(OverTheWire(payload));
    ASSERT_TRUE(d);
    EXPECT_EQ(d.value.interlace_index, 2);
    EXPECT_FALSE(d.value.millimetres);
    EXPECT_EQ(d.value.values, m.values);
    EXPECT_EQ(d.value.real_time_index, std::optional<std::uint8_t>(0xAB));

    m.real_time_index.reset();
    m.millimetres = true;
    const auto plain = DecodeMeasuredValues(OverTheWire(Encode(m)));
    ASSERT_TRUE(plain);
    EXPECT_FALSE(plain.value.real_time_index.has_value());
    EXPECT_TRUE(plain.value.millimetres);
}

TEST(LmsMessages, MalformedPayloadsAreTypedErrors) {
    // A count of 361 values in a payload that holds 3: rejected before any value is read.
    const Bytes short_scan{0xB0, 0x69, 0x41, 0x01, 0x02, 0x10};
    EXPECT_EQ(DecodeMeasuredValues(short_scan).error, MessageError::kBadSize);
    const Bytes too_many{0xB0, 0xFF, 0x43, 0x10};  // 1023 values
    EXPECT_EQ(DecodeMeasuredValues(too_many).error, MessageError::kBadValue);
    EXPECT_EQ(DecodeMeasuredValues(Bytes{0xA0, 0x00, 0x10}).error, MessageError::kWrongCommand);
    EXPECT_EQ(DecodeModeChange(Bytes{0x20, 0x00, 'S', 'I'}).error, MessageError::kBadSize);
    EXPECT_EQ(DecodeStatusReply(Bytes{0xB1, 0x10}).error, MessageError::kBadSize);
    EXPECT_EQ(DecodeConfigReply(Bytes(10, 0xF4)).error, MessageError::kBadSize);
    EXPECT_EQ(DecodeVariantReply(Bytes{0xBB, 0x07, 0xB4, 0, 0x32, 0, 0x10}).error,
              MessageError::kBadValue);
    EXPECT_EQ(DecodeTypeReply(Bytes{0xBA}).error, MessageError::kBadSize);
}

}  // namespace
}  // namespace sistr::sensor
