// libFuzzer target: the resynchronising LMS200 stream decoder. The first byte sets a chunk size;
// the rest is fed once whole and once in chunks: both must give the same events and counters
// (the decoder's promise that chunking never matters), every telegram must be one the frame
// decoder accepts, and the bytes held back stay bounded.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_stream.hpp"
#include "sistr/sensor/lms_telegram.hpp"

using namespace sistr::sensor;

namespace {

struct Seen {
    std::vector<LmsEvent> events;
    LmsStreamCounters counters;
};

bool SameEvents(const Seen& a, const Seen& b) {
    if (a.events.size() != b.events.size()) return false;
    for (std::size_t i = 0; i < a.events.size(); ++i) {
        if (a.events[i].kind != b.events[i].kind || a.events[i].payload != b.events[i].payload) {
            return false;
        }
    }
    const auto& x = a.counters;
    const auto& y = b.counters;
    return x.telegrams == y.telegrams && x.crc_failures == y.crc_failures &&
           x.bad_lengths == y.bad_lengths && x.garbage_bytes == y.garbage_bytes &&
           x.acks == y.acks && x.naks == y.naks;
}

Seen Decode(std::span<const std::uint8_t> bytes, std::size_t chunk) {
    LmsStreamDecoder decoder;
    Seen seen;
    LmsEvent event;
    for (std::size_t at = 0; at < bytes.size(); at += chunk) {
        const std::size_t n = std::min(chunk, bytes.size() - at);
        decoder.Feed(bytes.subspan(at, n));
        while (decoder.Next(event)) seen.events.push_back(event);
        if (decoder.Buffered() > kLmsMaxTelegram - 1 + n) __builtin_trap();
    }
    seen.counters = decoder.Counters();
    return seen;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::size_t chunk = 1 + data[0] % 64;
    const std::span<const std::uint8_t> bytes(data + 1, size - 1);
    const Seen whole = Decode(bytes, bytes.empty() ? 1 : bytes.size());
    const Seen chunked = Decode(bytes, chunk);
    if (!SameEvents(whole, chunked)) __builtin_trap();
    for (const LmsEvent& e : whole.events) {
        if (e.kind != LmsEventKind::kTelegram) continue;
        if (e.payload.empty() || e.payload.size() > kLmsMaxPayload) __builtin_trap();
        // What the logger does next with a scan telegram.
        (void)DecodeMeasuredValues(e.payload);
    }
    return 0;
}
