#pragma once
// The emulated device's reply to one request, for the tests that talk to LmsDevice bytes in,
// bytes out.
#include <cstdint>
#include <vector>

#include "sistr/sensor/lms_device.hpp"
#include "sistr/sensor/lms_stream.hpp"
#include "sistr/sensor/lms_telegram.hpp"

namespace sistr::sensor::lms_test {

// The payload of the telegram after the ACK in `bytes`, or empty when they are not ACK + reply.
inline std::vector<std::uint8_t> PayloadAfterAck(const std::vector<std::uint8_t>& bytes) {
    LmsStreamDecoder decoder;
    decoder.Feed(bytes);
    LmsEvent ack;
    LmsEvent reply;
    if (!decoder.Next(ack) || ack.kind != LmsEventKind::kAck || !decoder.Next(reply)) return {};
    return reply.payload;
}

// The ACKed reply's payload to `payload`, or empty when the device did not ACK and reply.
inline std::vector<std::uint8_t> Reply(LmsDevice& device,
                                       const std::vector<std::uint8_t>& payload) {
    return PayloadAfterAck(device.Receive(EncodeTelegram(kLmsDeviceAddress, payload)).bytes);
}

// As Reply, but {kLmsNak} when the device answered with a NAK alone.
inline std::vector<std::uint8_t> ReplyOrNak(LmsDevice& device,
                                            const std::vector<std::uint8_t>& payload) {
    const LmsDeviceOutput out = device.Receive(EncodeTelegram(kLmsDeviceAddress, payload));
    if (out.bytes == std::vector<std::uint8_t>{kLmsNak}) return {kLmsNak};
    return PayloadAfterAck(out.bytes);
}

}  // namespace sistr::sensor::lms_test
