#include "sistr/sensor/lms_telegram.hpp"

#include <string>

#include "sistr/core/error.hpp"
#include "sistr/sensor/lms_crc.hpp"

namespace sistr::sensor {

void AppendTelegram(std::uint8_t address, std::span<const std::uint8_t> payload,
                    std::vector<std::uint8_t>& out) {
    if (payload.empty() || payload.size() > kLmsMaxPayload) {
        throw Error("LMS telegram: payload of " + std::to_string(payload.size()) +
                    " bytes (expected 1 to " + std::to_string(kLmsMaxPayload) + ")");
    }
    const std::size_t start = out.size();
    const auto length = static_cast<std::uint16_t>(payload.size());
    out.push_back(kLmsStx);
    out.push_back(address);
    out.push_back(static_cast<std::uint8_t>(length & 0xFF));
    out.push_back(static_cast<std::uint8_t>(length >> 8));
    out.insert(out.end(), payload.begin(), payload.end());
    const std::uint16_t crc = LmsCrc16(std::span(out).subspan(start));
    out.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    out.push_back(static_cast<std::uint8_t>(crc >> 8));
}

std::vector<std::uint8_t> EncodeTelegram(std::uint8_t address,
                                         std::span<const std::uint8_t> payload) {
    std::vector<std::uint8_t> out;
    out.reserve(payload.size() + kLmsFrameOverhead);
    AppendTelegram(address, payload, out);
    return out;
}

const char* FrameStatusName(FrameStatus status) {
    switch (status) {
        case FrameStatus::kOk:
            return "ok";
        case FrameStatus::kNeedMore:
            return "need more bytes";
        case FrameStatus::kNotStx:
            return "no STX";
        case FrameStatus::kBadAddress:
            return "bad address";
        case FrameStatus::kBadLength:
            return "bad length";
        case FrameStatus::kBadCrc:
            return "bad CRC";
    }
    return "unknown";
}

FrameResult DecodeTelegram(std::span<const std::uint8_t> bytes, std::uint8_t expected_address) {
    FrameResult result;
    if (bytes.empty()) return result;
    if (bytes[0] != kLmsStx) return {FrameStatus::kNotStx, 0, 0, {}};
    if (bytes.size() < 2) return result;
    if (bytes[1] != expected_address) return {FrameStatus::kBadAddress, 0, bytes[1], {}};
    if (bytes.size() < kLmsHeaderSize) return result;
    const std::size_t length =
        static_cast<std::size_t>(bytes[2]) | (static_cast<std::size_t>(bytes[3]) << 8);
    if (length < 1 || length > kLmsMaxPayload) return {FrameStatus::kBadLength, 0, bytes[1], {}};
    const std::size_t frame_size = length + kLmsFrameOverhead;
    if (bytes.size() < frame_size) return result;
    const std::size_t crc_at = kLmsHeaderSize + length;
    const std::uint16_t wire_crc =
        static_cast<std::uint16_t>(bytes[crc_at] | (bytes[crc_at + 1] << 8));
    if (LmsCrc16(bytes.first(crc_at)) != wire_crc) {
        return {FrameStatus::kBadCrc, frame_size, bytes[1], {}};
    }
    return {FrameStatus::kOk, frame_size, bytes[1], bytes.subspan(kLmsHeaderSize, length)};
}

}  // namespace sistr::sensor
