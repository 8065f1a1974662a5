// sistr_bench_lms_decode: LMS200 telegram decoding throughput (resynchronising stream decoder
// + measured-values decoding) over a captured-like stream of 180/0.5 deg scans, in MB/s.
#include <chrono>
#include <cstdio>
#include <random>

#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_stream.hpp"

int main() {
    using namespace sistr::sensor;
    std::mt19937_64 rng(7);
    std::uniform_int_distribution<int> range(0, 8182);
    std::vector<std::uint8_t> stream;
    constexpr int kTelegrams = 2000;
    for (int k = 0; k < kTelegrams; ++k) {
        MeasuredValues m;
        for (int i = 0; i < 361; ++i) m.values.push_back(static_cast<std::uint16_t>(range(rng)));
        m.real_time_index = static_cast<std::uint8_t>(k);
        AppendTelegram(kLmsHostAddress, Encode(m), stream);
    }
    constexpr std::size_t kChunk = 4096;  // a typical read() from a serial device or socket
    std::size_t bytes = 0;
    std::uint64_t decoded = 0;
    std::uint64_t checksum = 0;
    const auto start = std::chrono::steady_clock::now();
    double elapsed_s = 0.0;
    while (elapsed_s < 1.0) {
        LmsStreamDecoder decoder;
        LmsEvent event;
        for (std::size_t at = 0; at < stream.size(); at += kChunk) {
            const std::size_t n = std::min(kChunk, stream.size() - at);
            decoder.Feed(std::span(stream).subspan(at, n));
            while (decoder.Next(event)) {
                const auto values = DecodeMeasuredValues(event.payload);
                if (values) {
                    ++decoded;
                    checksum += values.value.values[180];
                }
            }
        }
        bytes += stream.size();
        elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    std::printf("lms decode: %.1f MB/s (%llu telegrams of %zu bytes in %.2f s, checksum %llu)\n",
                static_cast<double>(bytes) / elapsed_s / 1e6,
                static_cast<unsigned long long>(decoded), stream.size() / kTelegrams, elapsed_s,
                static_cast<unsigned long long>(checksum));
    return decoded > 0 ? 0 : 1;
}
