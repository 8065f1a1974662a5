#pragma once
// A resynchronising decoder for an LMS200 byte stream that arrives in arbitrary chunks (serial
// line, TCP, pty). It looks for STX + the expected address, checks LEN against
// kLmsMaxPayload and then the CRC; on any failure it skips one byte and searches again, so a
// corrupted telegram costs that telegram only. ACK / NAK bytes between telegrams are events.
#include <cstdint>
#include <span>
#include <vector>

#include "sistr/sensor/lms_telegram.hpp"

namespace sistr::sensor {

struct LmsStreamCounters {
    std::uint64_t telegrams = 0;      // frames with a valid CRC
    std::uint64_t crc_failures = 0;   // complete frames whose CRC did not match
    std::uint64_t bad_lengths = 0;    // STX + address followed by LEN < 1 or > 812
    std::uint64_t garbage_bytes = 0;  // bytes skipped while searching for a frame
    std::uint64_t acks = 0;
    std::uint64_t naks = 0;
};

enum class LmsEventKind { kTelegram, kAck, kNak };

struct LmsEvent {
    LmsEventKind kind = LmsEventKind::kTelegram;
    std::vector<std::uint8_t> payload;  // kTelegram: the LEN bytes (command, data, status)
};

class LmsStreamDecoder {
  public:
    // expected_address: kLmsHostAddress for what a sensor sends, kLmsDeviceAddress for what a
    // host sends.
    explicit LmsStreamDecoder(std::uint8_t expected_address = kLmsHostAddress);

    void Feed(std::span<const std::uint8_t> bytes);
    // The next complete event, if the bytes fed so far hold one.
    bool Next(LmsEvent& event);
    // Bytes held waiting for the rest of a frame (at most kLmsMaxTelegram - 1 plus a chunk).
    std::size_t Buffered() const { return buffer_.size() - start_; }
    const LmsStreamCounters& Counters() const { return counters_; }
    void Reset();  // drops buffered bytes (e.g. after a baud change); counters are kept

  private:
    std::uint8_t address_;
    std::vector<std::uint8_t> buffer_;
    std::size_t start_ = 0;
    LmsStreamCounters counters_;
};

}  // namespace sistr::sensor
