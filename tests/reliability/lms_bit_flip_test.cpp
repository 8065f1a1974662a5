// An LMS200 byte stream with 1 % of its bits flipped, over a real socket: the emulated unit
// streams through a loopback proxy that flips each bit with probability 0.01 for a window of
// telegrams (after the handshake, which a real logger would simply retry). CRC failures are
// counted, no scan that differs from one the unit sent is delivered for storage, and the logger
// is back in step as soon as the bytes are clean again.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "sistr/sensor/lms_emulator.hpp"
#include "sistr/sensor/lms_logger.hpp"
#include "sistr/sensor/lms_telegram.hpp"
#include "tcp_proxy.hpp"

namespace sistr::sensor {
namespace {

using Bytes = std::vector<std::uint8_t>;
constexpr std::uint8_t kScanReply = 0xB0;

// Every scan different: value 0 is the sweep count, the others vary with it.
class CountingSource : public ScanSource {
  public:
    bool Measure(double t_s, const LmsVariant& variant, MeasuredScan& scan) override {
        const auto sweep = static_cast<std::uint16_t>(std::lround(t_s * 75.0));
        scan.values.resize(static_cast<std::size_t>(variant.BeamCount()));
        for (std::size_t i = 0; i < scan.values.size(); ++i) {
            scan.values[i] = static_cast<std::uint16_t>(1000 + (sweep * 7 + i * 13) % 3000);
        }
        scan.values[0] = sweep;
        return true;
    }
};

struct SentTelegram {
    std::uint64_t offset = 0;  // of its STX in the unit's byte stream
    Bytes frame;               // STX to CRC
};

// The unit's clean output cut into its telegrams (ACK bytes between them skipped).
std::vector<SentTelegram> SentScans(const Bytes& stream) {
    std::vector<SentTelegram> scans;
    std::size_t at = 0;
    while (at < stream.size()) {
        if (stream[at] != 0x02) {
            ++at;
            continue;
        }
        const FrameResult frame = DecodeTelegram(std::span(stream).subspan(at), kLmsHostAddress);
        if (frame.status != FrameStatus::kOk) break;  // the last one, cut short by the stop
        if (frame.payload[0] == kScanReply) {
            scans.push_back({at, Bytes(stream.begin() + static_cast<long>(at),
                                       stream.begin() + static_cast<long>(at + frame.size))});
        }
        at += frame.size;
    }
    return scans;
}

TEST(LmsBitFlips, OnePercentOfBitsFlippedCountsCrcFailuresStoresNoCorruptScanAndStaysInSync) {
    constexpr int kScansBeforeNoise = 50;
    // Fewer than 256, so the real-time index (mod 256) still tells how many scans were lost.
    constexpr int kNoisyTelegrams = 200;
    constexpr std::uint64_t kScansWanted = 300;
    const LmsVariant variant{100, 100, true};  // 101 values: 214-byte telegrams

    CountingSource source;
    LmsEmulator emulator(source, {{}, LmsClockMode::kAccelerated});
    const int unit_port = emulator.StartTcp(0);

    // The noise covers whole telegrams: kNoisyTelegrams of them, from the 51st scan telegram
    // of the unit's clean output on (the handshake stays clean). The tamper frames the clean
    // bytes itself and records where the noise began and ended.
    std::uint64_t noisy_from = 0, noisy_to = 0;
    std::mt19937_64 rng(20261212);
    std::bernoulli_distribution flip(0.01);
    std::uint64_t flipped_bits = 0, noisy_bits = 0;
    std::int64_t telegram = -1;  // index of the telegram the framer is in
    std::int64_t first_noisy = std::numeric_limits<std::int64_t>::max();
    std::size_t header = 0, body = 0;  // framer: next header byte, body bytes still to come
    testing::TcpProxy proxy(unit_port, [&](std::span<std::uint8_t> bytes, std::uint64_t offset) {
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            const std::uint8_t clean = bytes[i];
            bool in_telegram = true;
            if (header == 1) {  // ADDR
                header = 2;
            } else if (header == 2) {  // LEN, low byte
                body = clean;
                header = 3;
            } else if (header == 3) {  // LEN, high byte; then the payload and the CRC
                body |= std::size_t{clean} << 8;
                body += 2;
                header = 4;
            } else if (body > 0) {
                // The command byte: the first scan telegram fixes where the noise starts.
                if (header == 4 && clean == kScanReply &&
                    first_noisy == std::numeric_limits<std::int64_t>::max()) {
                    first_noisy = telegram + kScansBeforeNoise;
                }
                header = 0;
                --body;
            } else if (clean == 0x02) {
                ++telegram;
                header = 1;
            } else {
                in_telegram = false;  // ACK / NAK between telegrams
            }
            if (!in_telegram || telegram < first_noisy || telegram >= first_noisy + kNoisyTelegrams)
                continue;
            if (noisy_bits == 0) noisy_from = offset + i;
            noisy_to = offset + i + 1;
            for (int bit = 0; bit < 8; ++bit) {
                ++noisy_bits;
                if (flip(rng)) {
                    bytes[i] ^= static_cast<std::uint8_t>(1u << bit);
                    ++flipped_bits;
                }
            }
        }
    });

    LmsLoggerConfig config;
    config.endpoint = LmsEndpoint::Tcp("127.0.0.1:" + std::to_string(proxy.Port()));
    config.variant = variant;
    config.anchor = LmsAnchor::AtRunTime(0.0);
    config.unwrap_by_arrival = false;  // the accelerated run clock is not the wall clock
    LmsLogger logger(config);
    ASSERT_NO_THROW(logger.Handshake());
    std::vector<Bytes> delivered;
    const LmsRunEnd end = logger.Run(
        [&](const MeasuredScan&, const LmsScanInfo& info) { delivered.push_back(info.telegram); },
        kScansWanted, 5.0);
    const LmsLoggerCounters counters = logger.Counters();
    emulator.Stop();
    ASSERT_EQ(end, LmsRunEnd::kScanCount);
    ASSERT_EQ(delivered.size(), kScansWanted);

    // The noise was 1 % of the bits it covered.
    ASSERT_GT(noisy_bits, 0u) << "telegrams framed " << telegram << ", first noisy " << first_noisy;
    EXPECT_NEAR(static_cast<double>(flipped_bits) / static_cast<double>(noisy_bits), 0.01, 0.001);

    const std::vector<SentTelegram> sent = SentScans(proxy.ServerBytes());
    // Keyed by the frame's bytes as a string: GCC 12 warns falsely on vector<uint8_t> keys.
    const auto key = [](const Bytes& b) { return std::string(b.begin(), b.end()); };
    std::map<std::string, std::size_t> index_of;
    for (std::size_t k = 0; k < sent.size(); ++k) index_of[key(sent[k].frame)] = k;

    // No corrupt scan: each delivered telegram is, byte for byte, one the unit sent, in order.
    std::size_t last = 0;
    for (std::size_t d = 0; d < delivered.size(); ++d) {
        const auto found = index_of.find(key(delivered[d]));
        ASSERT_NE(found, index_of.end())
            << "scan " << d << " was never sent: a corrupt scan passed";
        if (d > 0) {
            EXPECT_GT(found->second, last) << d;
        }
        last = found->second;
    }
    // Hit telegrams: those inside the noise.
    std::size_t hit = 0;
    for (const SentTelegram& s : sent) {
        if (s.offset + s.frame.size() > noisy_from && s.offset < noisy_to) ++hit;
    }
    EXPECT_EQ(hit, static_cast<std::size_t>(kNoisyTelegrams));
    // At 1 % of 1712 bits a telegram all but never survives; each costs a CRC failure, or a
    // bad length / garbage when its header was hit.
    EXPECT_GE(counters.stream.crc_failures, hit / 2);
    EXPECT_GT(counters.stream.garbage_bytes, 0u);
    EXPECT_EQ(counters.malformed_scans, 0u);
    // In step again: every scan the unit sent after the noise up to the last one delivered
    // arrived, and the gap is counted as dropped scans.
    std::size_t after_noise = 0;
    for (std::size_t k = 0; k <= last; ++k) {
        if (sent[k].offset < noisy_to) continue;
        ++after_noise;
        EXPECT_TRUE(std::find(delivered.begin(), delivered.end(), sent[k].frame) != delivered.end())
            << "scan " << k << " after the noise was lost";
    }
    EXPECT_GE(after_noise, kScansWanted - kScansBeforeNoise - 5);
    std::printf(
        "%llu of %llu bits flipped over %zu telegrams; CRC failures %llu, bad lengths %llu, "
        "garbage bytes %llu, dropped scans %llu, scans delivered %zu (all as sent)\n",
        static_cast<unsigned long long>(flipped_bits), static_cast<unsigned long long>(noisy_bits),
        hit, static_cast<unsigned long long>(counters.stream.crc_failures),
        static_cast<unsigned long long>(counters.stream.bad_lengths),
        static_cast<unsigned long long>(counters.stream.garbage_bytes),
        static_cast<unsigned long long>(counters.dropped_scans), delivered.size());
    EXPECT_GE(counters.dropped_scans, hit - 2);
    EXPECT_LE(counters.dropped_scans, hit);
}

}  // namespace
}  // namespace sistr::sensor
