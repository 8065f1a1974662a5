#pragma once
// The emulated device's reply to one request, for the tests that talk to LmsDevice bytes in,
// bytes out.
#include <cstdint>
#include <vector>

#include "sistr/sensor/lms_device.hpp"
#include "sistr/sensor/lms_stream.hpp"
#include "sistr/sensor/lms_telegram.hpp"

namespace sistr::sensor::lms_test {

// The ACKed reply's payload to `payload`, or empty when the device did not ACK and reply.
inline std::vector<std::uint8_t> Reply(LmsDevice& device,
                                       const std::vector<std::uint8_t>& payload) {
    const LmsDeviceOutput out = device.Receive(EncodeTelegram(kLmsDeviceAddress, payload));
    LmsStreamDecoder decoder;
    decoder.Feed(out.bytes);
    LmsEvent ack;
    LmsEvent reply;
    if (!decoder.Next(ack) || ack.kind != LmsEventKind::kAck || !decoder.Next(reply)) return {};
    return reply.payload;
}

}  // namespace sistr::sensor::lms_test
