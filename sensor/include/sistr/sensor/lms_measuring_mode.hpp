#pragma once
// The LMS2xx measuring modes (configuration block D): how many of a measured value's 16 bits
// carry the range and what the bits above it flag. Codes: sicktoolbox's
// sick_lms_2xx_measuring_mode_t; bit layouts: its _extractSickMeasurementValues (the telegram
// listing's measured-value format per mode). The 8 m / 80 m modes carry 13 range bits (8.191 m
// in mm, 81.91 m in cm), the 16 m modes 14, the 32 m modes 15, the 32 m immediate mode 16.
#include <cstdint>
#include <string>

namespace sistr::sensor {

struct LmsMeasuringMode {
    std::uint8_t code = 0;
    int range_bits = 13;
    std::uint16_t flag_mask = 0;  // the bits above the range: fields, dazzle or reflector levels
    const char* name = "";
    // Where the mode puts each flag (0: the mode does not carry it). The reflector modes carry
    // reflector levels instead, which the emulator leaves at 0 (it models no reflectivity).
    std::uint16_t field_a_bit = 0;
    std::uint16_t field_b_bit = 0;
    std::uint16_t field_c_bit = 0;
    std::uint16_t dazzle_bit = 0;

    std::uint16_t RangeMask() const { return static_cast<std::uint16_t>((1u << range_bits) - 1u); }
    // The special codes sit at the top of the range bits: in the 13-bit modes 8183 (above the
    // maximum range) and 8186..8191 (errors, reference "Measured values"). For the wider modes
    // the emulator moves them up by the same offset from the top (an assumption: the reference
    // quotes only the 13-bit codes), so 32 m mode says "above maximum" as 32759.
    std::uint16_t AboveMaximum() const { return static_cast<std::uint16_t>(RangeMask() - 8u); }
    // The longest range the mode sends as a range, in the configured units: 8182 (8.182 m in
    // mm, 81.82 m in cm), 16374 (16 m modes), 32758 (32 m modes), 65526 (immediate).
    std::uint16_t MaxRange() const { return static_cast<std::uint16_t>(AboveMaximum() - 1u); }
};

// The modes the emulated LMS200 accepts (8/80 m: 0x00 fields A, B, dazzle; 0x01 reflector bits
// in 8 levels; 0x02 fields A, B, C; 16 m: 0x03 reflector in 4 levels, 0x04 fields A, B; 32 m:
// 0x05 reflector in 2 levels, 0x06 field A, 0x0F immediate, no flags). nullptr for any other
// code (0x3F reflectivity values are not emulated).
const LmsMeasuringMode* FindMeasuringMode(std::uint8_t code);
// "0x06 (32 m; field A, ranges to 32758 units)", for messages; "0x3F (unknown)" otherwise.
std::string DescribeMeasuringMode(std::uint8_t code);

// A value of the scan source (scan_source.hpp: a range in the units, or a kScan* code) as the
// device sends it in `mode`: a range above mode.MaxRange() becomes the mode's "above maximum"
// (what a real unit in that mode reports), a code the mode's code at the same distance below
// its top; flags clear (lms_field_flags.hpp adds them).
std::uint16_t EncodeRangeForMode(std::uint16_t source_value, const LmsMeasuringMode& mode);

// The recording's range of one value sent in `mode` (0 = no return): the range bits, with the
// mode's special codes mapped to 0 and the flag bits dropped. An unknown mode is read as 0x00.
std::uint16_t RecordedRange(std::uint16_t value, std::uint8_t measuring_mode);

}  // namespace sistr::sensor
