// Writes the binary seed corpora of the LMS200 fuzz targets with the project's own encoders:
// well-formed telegrams of each message the logger meets, and streams that mix them with
// garbage, ACK / NAK and a corrupted CRC. Usage: fuzz_make_seeds CORPUS_DIR (fuzz/corpus).
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_telegram.hpp"

using namespace sistr::sensor;
using Bytes = std::vector<std::uint8_t>;

namespace {

void Write(const std::filesystem::path& file, const Bytes& bytes) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(bytes.data()),
              static_cast<std::streamsize>(bytes.size()));
}

Bytes Scan(int count, bool millimetres, bool index) {
    MeasuredValues m;
    m.millimetres = millimetres;
    for (int k = 0; k < count; ++k) m.values.push_back(static_cast<std::uint16_t>(500 + 7 * k));
    m.values[0] = 8183;  // a special code (no return) among the ranges
    if (index) m.real_time_index = 42;
    return EncodeTelegram(kLmsHostAddress, Encode(m));
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: fuzz_make_seeds CORPUS_DIR\n";
        return 2;
    }
    const std::filesystem::path corpus = argv[1];
    const std::vector<std::pair<std::string, Bytes>> telegrams = {
        {"scan_181_mm_index", Scan(181, true, true)},
        {"scan_361_cm", Scan(361, false, false)},
        {"scan_401_mm_index", Scan(401, true, true)},
        {"status_reply", EncodeTelegram(kLmsHostAddress, Encode(StatusReply{}))},
        {"type_reply", EncodeTelegram(kLmsHostAddress, Encode(TypeReply{}))},
        {"variant_reply", EncodeTelegram(kLmsHostAddress, Encode(VariantReply{}))},
        {"config_reply", EncodeTelegram(kLmsHostAddress, Encode(ConfigReply{}))},
        {"config_write_reply", EncodeTelegram(kLmsHostAddress, Encode(ConfigWriteReply{}))},
        {"mode_reply", EncodeTelegram(kLmsHostAddress, Encode(ModeReply{}))},
        {"error_reply", EncodeTelegram(kLmsHostAddress, Encode(ErrorReply{{1, 2}, kLmsStatusOk}))},
        {"mode_change_request", EncodeTelegram(kLmsDeviceAddress, Encode(ModeChange{}))},
        {"config_write_request", EncodeTelegram(kLmsDeviceAddress, Encode(ConfigWrite{}))},
        {"variant_request", EncodeTelegram(kLmsDeviceAddress, Encode(VariantRequest{}))},
    };
    for (const auto& [name, bytes] : telegrams) Write(corpus / "fuzz_lms_telegram" / name, bytes);

    // Streams: the first byte is the target's chunk size.
    Bytes stream = {17, 0x00, 0x13, kLmsAck};
    for (const auto& [name, bytes] : telegrams) {
        if (bytes[1] != kLmsHostAddress) continue;
        stream.insert(stream.end(), bytes.begin(), bytes.end());
        stream.push_back(0x55);  // a byte of noise between frames
    }
    Write(corpus / "fuzz_lms_stream" / "mixed", stream);
    Bytes corrupted = {5};
    Bytes bad_crc = Scan(181, true, true);
    bad_crc[100] ^= 0x10;
    corrupted.insert(corrupted.end(), bad_crc.begin(), bad_crc.end());
    corrupted.push_back(kLmsNak);
    const Bytes good = Scan(181, true, true);
    corrupted.insert(corrupted.end(), good.begin(), good.end());
    Write(corpus / "fuzz_lms_stream" / "crc_failure_then_scan", corrupted);
    Bytes oversize = {64, 0x02, kLmsHostAddress, 0xFF, 0x7F};  // LEN 32767: beyond the limit
    oversize.insert(oversize.end(), good.begin(), good.end());
    Write(corpus / "fuzz_lms_stream" / "bad_length_then_scan", oversize);
    std::cout << "seeds written under " << corpus.string() << "\n";
    return 0;
}
