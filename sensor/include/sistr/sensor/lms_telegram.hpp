#pragma once
// The LMS200 telegram frame (docs/lms200.md; SICK telegram listing via sicktoolbox
// SickLMS2xxMessage): STX | ADDR | LEN lo | LEN hi | payload | CRC lo | CRC hi, LEN counting
// the payload (command, data, status) only, the CRC (lms_crc.hpp) covering STX..payload.
// Encoding and decoding are functions on bytes, shared by the emulated device and the logger.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sistr::sensor {

inline constexpr std::uint8_t kLmsStx = 0x02;            // start of text
inline constexpr std::uint8_t kLmsAck = 0x06;            // request accepted, reply follows
inline constexpr std::uint8_t kLmsNak = 0x15;            // request refused (unknown, bad CRC)
inline constexpr std::uint8_t kLmsDeviceAddress = 0x00;  // host to sensor (default address)
inline constexpr std::uint8_t kLmsHostAddress = 0x80;    // sensor to host: device address | 0x80
inline constexpr std::uint8_t kLmsReplyBit = 0x80;       // reply code = request code + 0x80
inline constexpr std::size_t kLmsMaxPayload = 812;       // largest LEN (reference, "Frame")
inline constexpr std::size_t kLmsHeaderSize = 4;         // STX, ADDR, LEN (2)
inline constexpr std::size_t kLmsCrcSize = 2;
inline constexpr std::size_t kLmsFrameOverhead = kLmsHeaderSize + kLmsCrcSize;
inline constexpr std::size_t kLmsMaxTelegram = kLmsMaxPayload + kLmsFrameOverhead;

// Appends one framed telegram to `out`. Throws sistr::Error when the payload is empty or longer
// than kLmsMaxPayload (a bug in the caller, not a wire failure).
void AppendTelegram(std::uint8_t address, std::span<const std::uint8_t> payload,
                    std::vector<std::uint8_t>& out);
std::vector<std::uint8_t> EncodeTelegram(std::uint8_t address,
                                         std::span<const std::uint8_t> payload);

enum class FrameStatus {
    kOk,
    kNeedMore,    // a valid prefix: more bytes must arrive before a verdict
    kNotStx,      // the first byte is not STX
    kBadAddress,  // STX is not followed by the expected address
    kBadLength,   // LEN < 1 or LEN > kLmsMaxPayload
    kBadCrc,      // the whole frame arrived and its CRC does not match
};
const char* FrameStatusName(FrameStatus status);

struct FrameResult {
    FrameStatus status = FrameStatus::kNeedMore;
    std::size_t size = 0;  // bytes of the frame (kOk, kBadCrc)
    std::uint8_t address = 0;
    std::span<const std::uint8_t> payload;  // into the caller's bytes (kOk only)
};

// Decodes the telegram that starts at bytes[0], addressed to `expected_address`. LEN is checked
// against kLmsMaxPayload before the frame's extent is trusted.
FrameResult DecodeTelegram(std::span<const std::uint8_t> bytes, std::uint8_t expected_address);

// Wire time of `byte_count` bytes: 1 start bit, 8 data bits, 1 stop bit per byte.
inline double SerialSeconds(std::size_t byte_count, int baud) {
    return static_cast<double>(byte_count) * 10.0 / static_cast<double>(baud);
}

}  // namespace sistr::sensor
