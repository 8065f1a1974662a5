// libFuzzer target: the CSV readers of a recording, gantry.csv and scans.csv (spec section 3).
// The first byte chooses the reader and, for scans.csv, the beam count the header must match.
#include <cstddef>
#include <cstdint>

#include "fuzz_input_file.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/scans_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 1) return 0;
    const std::uint8_t selector = data[0];
    try {
        if (selector & 1) {
            const auto file = sistr::fuzz::WriteInput("gantry.csv", data + 1, size - 1);
            (void)sistr::recording::ReadGantryCsv(file);
        } else {
            // 181, 361 and 401 beams are the LMS200's; the others probe the header check.
            const int beams[] = {181, 361, 401, 1, 3, 101};
            const auto file = sistr::fuzz::WriteInput("scans.csv", data + 1, size - 1);
            (void)sistr::recording::ReadScansCsv(file, beams[(selector >> 1) % 6]);
        }
    } catch (const sistr::Error&) {
    }
    return 0;
}
