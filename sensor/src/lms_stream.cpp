#include "sistr/sensor/lms_stream.hpp"

namespace sistr::sensor {

LmsStreamDecoder::LmsStreamDecoder(std::uint8_t expected_address) : address_(expected_address) {}

void LmsStreamDecoder::Feed(std::span<const std::uint8_t> bytes) {
    // Compact before growing, so the buffer stays near one telegram's size.
    if (start_ > 0 && start_ * 2 >= buffer_.size()) {
        buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start_));
        start_ = 0;
    }
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

bool LmsStreamDecoder::Next(LmsEvent& event) {
    while (start_ < buffer_.size()) {
        const std::span<const std::uint8_t> rest = std::span(buffer_).subspan(start_);
        const FrameResult frame = DecodeTelegram(rest, address_);
        switch (frame.status) {
            case FrameStatus::kNeedMore:
                return false;
            case FrameStatus::kOk:
                event.kind = LmsEventKind::kTelegram;
                event.payload.assign(frame.payload.begin(), frame.payload.end());
                start_ += frame.size;
                ++counters_.telegrams;
                return true;
            case FrameStatus::kNotStx:
                ++start_;
                if (rest[0] == kLmsAck || rest[0] == kLmsNak) {
                    const bool ack = rest[0] == kLmsAck;
                    ++(ack ? counters_.acks : counters_.naks);
                    event.kind = ack ? LmsEventKind::kAck : LmsEventKind::kNak;
                    event.payload.clear();
                    return true;
                }
                ++counters_.garbage_bytes;
                break;
            case FrameStatus::kBadCrc:
                ++counters_.crc_failures;
                ++counters_.garbage_bytes;
                ++start_;
                break;
            case FrameStatus::kBadLength:
                ++counters_.bad_lengths;
                ++counters_.garbage_bytes;
                ++start_;
                break;
            case FrameStatus::kBadAddress:
                ++counters_.garbage_bytes;
                ++start_;
                break;
        }
    }
    return false;
}

void LmsStreamDecoder::Reset() {
    buffer_.clear();
    start_ = 0;
}

}  // namespace sistr::sensor
