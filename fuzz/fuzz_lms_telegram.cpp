// libFuzzer target: one LMS200 telegram from untrusted bytes, then every message decoder on its
// payload. A decoder may refuse anything; it must never read outside the bytes or crash.
#include <cstddef>
#include <cstdint>
#include <span>

#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/lms_telegram.hpp"

using namespace sistr::sensor;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::span<const std::uint8_t> bytes(data, size);
    for (const std::uint8_t address : {kLmsHostAddress, kLmsDeviceAddress}) {
        const FrameResult frame = DecodeTelegram(bytes, address);
        if (frame.status == FrameStatus::kOk || frame.status == FrameStatus::kBadCrc) {
            if (frame.size > size || frame.size < kLmsFrameOverhead + 1) __builtin_trap();
        }
        if (frame.status != FrameStatus::kOk) continue;
        if (frame.payload.size() > kLmsMaxPayload) __builtin_trap();
        const Payload p = frame.payload;
        (void)DecodeModeChange(p);
        (void)DecodeModeReply(p);
        (void)DecodeScanRequest(p);
        (void)DecodeStatusReply(p);
        (void)DecodeErrorReply(p);
        (void)DecodeTypeReply(p);
        (void)DecodeVariantRequest(p);
        (void)DecodeVariantReply(p);
        (void)DecodeConfigReply(p);
        (void)DecodeConfigWrite(p);
        (void)DecodeConfigWriteReply(p);
        const auto scan = DecodeMeasuredValues(p);
        if (scan && scan.value.values.size() > kLmsMaxValues) __builtin_trap();
    }
    // The payload decoders also straight on the raw bytes (what a buggy framer could hand them).
    (void)DecodeMeasuredValues(bytes);
    (void)DecodeConfigReply(bytes);
    (void)DecodeTypeReply(bytes);
    return 0;
}
