// The logger's merge of interlaced partial scans (lms_scan_assembler.hpp) when the stream does
// not begin with a scan's first sweep: the sweeps before the first offset-0 one belong to a
// scan whose start the logger never saw, which is not a dropped scan.
#include "lms_scan_assembler.hpp"

#include <gtest/gtest.h>

#include "sistr/sensor/lms_output_mode.hpp"

namespace sistr::sensor {
namespace assembler_test {  // named: the unity build joins this file with other LMS tests

using detail::LmsScanAssembler;

// The 0xB0 payload of sweep j (0..3) of a 100 / 0.25 deg scan: beams j, j + 4, ... valued v.
std::vector<std::uint8_t> Sweep(int j, std::uint16_t v) {
    MeasuredValues part;
    part.interlace_index = j;  // 0.25 deg units: sweep j's offset
    part.values.assign(j == 0 ? 101u : 100u, v);
    return Encode(part);
}

TEST(LmsScanAssembler, AStreamThatStartsMidScanWaitsForOffsetZeroWithoutADrop) {
    LmsScanAssembler assembler(MakeOutput(0, 0, 0, true), {100, 25, true}, 0x00);
    MeasuredValues scan;
    // Joined at sweep 2 of a scan: 2 and 3 are skipped, neither incomplete nor a scan.
    EXPECT_EQ(assembler.Add(Sweep(2, 7), scan), LmsScanAssembler::Result::kPart);
    EXPECT_EQ(assembler.Add(Sweep(3, 7), scan), LmsScanAssembler::Result::kPart);
    for (int j = 0; j < 3; ++j)
        EXPECT_EQ(assembler.Add(Sweep(j, 100), scan), LmsScanAssembler::Result::kPart);
    ASSERT_EQ(assembler.Add(Sweep(3, 100), scan), LmsScanAssembler::Result::kScan);
    EXPECT_EQ(scan.values, std::vector<std::uint16_t>(401, 100));
}

TEST(LmsScanAssembler, OnceSynchronisedAScanMissingASweepIsIncomplete) {
    LmsScanAssembler assembler(MakeOutput(0, 0, 0, true), {100, 25, true}, 0x00);
    MeasuredValues scan;
    EXPECT_EQ(assembler.Add(Sweep(0, 1), scan), LmsScanAssembler::Result::kPart);
    EXPECT_EQ(assembler.Add(Sweep(1, 1), scan), LmsScanAssembler::Result::kPart);
    EXPECT_EQ(assembler.Add(Sweep(3, 1), scan), LmsScanAssembler::Result::kIncomplete);  // no 2
}

}  // namespace assembler_test
}  // namespace sistr::sensor
