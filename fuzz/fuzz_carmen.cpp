// libFuzzer target: the CARMEN log reader (FLASER, ROBOTLASER1, ODOM lines) on untrusted text.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/carmen_log.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto file = sistr::fuzz::WriteInput("fuzz.log", data, size);
    try {
        (void)sistr::recording::ReadCarmenLog(file);
    } catch (const sistr::Error&) {
    }
    return 0;
}
