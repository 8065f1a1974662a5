// libFuzzer target: recording.json (spec section 2) from untrusted text. Refusals are
// sistr::Error naming the field; any other exception, or a crash, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sistr/core/error.hpp"
#include "sistr/recording/recording_metadata.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        (void)sistr::recording::ParseRecordingMetadata(text, "fuzz/recording.json");
    } catch (const sistr::Error&) {
    }
    return 0;
}
