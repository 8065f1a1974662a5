#pragma once
// The telegrams of the measured-value modes (lms_output_mode.hpp), Encode + Decode pairs as in
// lms_messages.hpp. Layouts: sicktoolbox's _parseSickScanProfileB6 / B7 / BF (the telegram
// listing's blocks A..E), after the command byte:
//   0xB6  samples (u8) | count word | values | [real-time index] | status
//   0xB7  first (u16) | last (u16) | count word | values | [real-time index] | status
//   0xBF  samples (u8) | first (u16) | last (u16) | count word | values | [index] | status
// The count word and the values are those of 0xB0 (count bits 0-9, interlace 11-12, units
// 14-15); first and last number the values from 1. Whether the real-time index is present
// follows from LEN, as for 0xB0.
#include <cstdint>
#include <vector>

#include "sistr/sensor/lms_messages.hpp"

namespace sistr::sensor {

struct MeanValues {
    std::uint8_t samples = 2;
    MeasuredValues block;  // interlace index 0
};
struct SubRangeValues {
    std::uint16_t first = 1;
    std::uint16_t last = 1;
    MeasuredValues block;  // last - first + 1 values
};
struct MeanSubRangeValues {
    std::uint8_t samples = 2;
    std::uint16_t first = 1;
    std::uint16_t last = 1;
    MeasuredValues block;
};

std::vector<std::uint8_t> Encode(const MeanValues& m);
std::vector<std::uint8_t> Encode(const SubRangeValues& m);
std::vector<std::uint8_t> Encode(const MeanSubRangeValues& m);

// kBadValue also when the value count does not match first..last.
Decoded<MeanValues> DecodeMeanValues(Payload p);
Decoded<SubRangeValues> DecodeSubRangeValues(Payload p);
Decoded<MeanSubRangeValues> DecodeMeanSubRangeValues(Payload p);

}  // namespace sistr::sensor
