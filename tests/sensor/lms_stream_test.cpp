// The resynchronising stream decoder: garbage, truncated and oversize telegrams, wrong CRCs,
// random bit flips, arbitrary chunking.
#include "sistr/sensor/lms_stream.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "sistr/sensor/lms_messages.hpp"

namespace sistr::sensor {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes ScanPayload(std::uint16_t first, std::size_t n = 361) {
    MeasuredValues m;
    for (std::size_t i = 0; i < n; ++i)
        m.values.push_back(static_cast<std::uint16_t>((first + i) % 8000));
    return Encode(m);
}

std::vector<Bytes> DecodeAll(LmsStreamDecoder& decoder, const Bytes& stream, std::size_t chunk) {
    std::vector<Bytes> payloads;
    LmsEvent event;
    for (std::size_t at = 0; at < stream.size(); at += chunk) {
        const std::size_t n = std::min(chunk, stream.size() - at);
        decoder.Feed(std::span(stream).subspan(at, n));
        while (decoder.Next(event)) {
            if (event.kind == LmsEventKind::kTelegram) payloads.push_back(event.payload);
        }
    }
    return payloads;
}

TEST(LmsStream, FindsEveryTelegramBetweenGarbageInAnyChunking) {
    Bytes stream{0x00, 0x02, 0x13, 0xFF};  // a lone STX followed by a wrong address
    std::vector<Bytes> sent;
    for (std::uint16_t k = 0; k < 5; ++k) {
        sent.push_back(ScanPayload(static_cast<std::uint16_t>(k * 7)));
        AppendTelegram(kLmsHostAddress, sent.back(), stream);
        stream.insert(stream.end(), {0x55, 0x02});
    }
    for (const std::size_t chunk :
         {std::size_t{1}, std::size_t{7}, std::size_t{733}, stream.size()}) {
        LmsStreamDecoder decoder;
        EXPECT_EQ(DecodeAll(decoder, stream, chunk), sent) << "chunk " << chunk;
        EXPECT_EQ(decoder.Counters().telegrams, 5u);
        EXPECT_EQ(decoder.Counters().crc_failures, 0u);
        EXPECT_EQ(decoder.Counters().garbage_bytes, 4u + 2u * 4u + 1u);  // last STX still held
    }
}

TEST(LmsStream, SkipsTruncatedOversizeAndWrongCrcTelegramsAndStaysInSync) {
    const Bytes good_a = EncodeTelegram(kLmsHostAddress, ScanPayload(1));
    const Bytes good_b = EncodeTelegram(kLmsHostAddress, ScanPayload(2));
    Bytes wrong_crc = EncodeTelegram(kLmsHostAddress, ScanPayload(3));
    wrong_crc.back() ^= 0xFF;
    const Bytes truncated(good_a.begin(), good_a.begin() + 100);
    const Bytes oversize{0x02, 0x80, 0xFF, 0x7F, 0xB0, 0x00};  // LEN 32767 > 812
    Bytes stream;
    for (const Bytes* part :
         std::initializer_list<const Bytes*>{&good_a, &truncated, &wrong_crc, &oversize, &good_b}) {
        stream.insert(stream.end(), part->begin(), part->end());
    }
    LmsStreamDecoder decoder;
    const auto payloads = DecodeAll(decoder, stream, 64);
    ASSERT_EQ(payloads.size(), 2u);
    EXPECT_EQ(payloads[0], ScanPayload(1));
    EXPECT_EQ(payloads[1], ScanPayload(2));
    EXPECT_EQ(decoder.Counters().bad_lengths, 1u);
    // The truncated one swallows the start of the wrong-CRC one and fails its CRC; the wrong-CRC
    // frame fails its own.
    EXPECT_EQ(decoder.Counters().crc_failures, 2u);
    EXPECT_EQ(decoder.Buffered(), 0u);
}

TEST(LmsStream, ReportsAckAndNakBetweenTelegrams) {
    Bytes stream{kLmsAck};
    AppendTelegram(kLmsHostAddress, Encode(ModeReply{}), stream);
    stream.push_back(kLmsNak);
    LmsStreamDecoder decoder;
    decoder.Feed(stream);
    LmsEvent event;
    ASSERT_TRUE(decoder.Next(event));
    EXPECT_EQ(event.kind, LmsEventKind::kAck);
    ASSERT_TRUE(decoder.Next(event));
    EXPECT_EQ(event.kind, LmsEventKind::kTelegram);
    ASSERT_TRUE(decoder.Next(event));
    EXPECT_EQ(event.kind, LmsEventKind::kNak);
    EXPECT_FALSE(decoder.Next(event));
}

TEST(LmsStream, OnePercentBitFlipsCostOnlyTheHitTelegramsAndKeepTheDecoderInStep) {
    std::mt19937_64 rng(20240611);
    std::bernoulli_distribution flip(0.01 / 8.0);  // per bit: about 1 % of bytes hit
    Bytes stream;
    std::vector<Bytes> intact;
    std::vector<Bytes> sent_corrupted;  // the payload bytes as they went out, when still framed
    int corrupted = 0;
    for (int k = 0; k < 400; ++k) {
        const Bytes payload = ScanPayload(static_cast<std::uint16_t>(k), 20 + k % 50);
        Bytes telegram = EncodeTelegram(kLmsHostAddress, payload);
        bool hit = false;
        for (auto& byte : telegram) {
            for (int bit = 0; bit < 8; ++bit) {
                if (flip(rng)) {
                    byte ^= static_cast<std::uint8_t>(1u << bit);
                    hit = true;
                }
            }
        }
        if (hit) {
            ++corrupted;
            sent_corrupted.emplace_back(telegram.begin() + 4, telegram.end() - 2);
        } else {
            intact.push_back(payload);
        }
        stream.insert(stream.end(), telegram.begin(), telegram.end());
    }
    stream.insert(stream.end(), kLmsMaxTelegram, 0x00);  // lets a corrupted LEN run out
    ASSERT_GT(corrupted, 20);
    LmsStreamDecoder decoder;
    const auto payloads = DecodeAll(decoder, stream, 257);
    // Every intact telegram comes out, in order. The LMS CRC misses some multi-bit errors (two
    // flips that cancel through its previous-byte term), so a few hit telegrams may pass too:
    // each must be a frame as it was sent, never bytes spliced across frame boundaries.
    std::size_t next_intact = 0;
    int passed_corrupted = 0;
    for (const Bytes& p : payloads) {
        if (next_intact < intact.size() && p == intact[next_intact]) {
            ++next_intact;
        } else {
            EXPECT_NE(std::find(sent_corrupted.begin(), sent_corrupted.end(), p),
                      sent_corrupted.end());
            ++passed_corrupted;
        }
    }
    EXPECT_EQ(next_intact, intact.size());
    EXPECT_LE(passed_corrupted, corrupted / 10);
    EXPECT_GE(decoder.Counters().crc_failures + decoder.Counters().bad_lengths,
              static_cast<std::uint64_t>(corrupted / 2));
}

}  // namespace
}  // namespace sistr::sensor
