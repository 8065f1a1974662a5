#pragma once
// The flag bits the emulated LMS200 sets beside each measured value (field A, B, C, dazzle;
// where each sits depends on the measuring mode, lms_measuring_mode.hpp).
//
// A real unit evaluates the protective fields a host taught it (telegrams 0x40 / 0x45, which
// the emulator does not have). Without them the emulator uses the simplest fields a driver
// author can predict: each field is a circle of radius r around the unit, and a value's field
// bit is set when it is a range (not a special code) shorter than r. Field A is the nearest
// (the protective field), B the warning field beyond it, C the farthest; a radius of 0 turns
// a field off. The dazzle bit is set when the unit was dazzled (the value is the dazzle code
// 8190) and dazzle is evaluated (availability bit 0x04, "dazzle without effect", clear). None
// of the emulator's sources reports dazzle (smoke scatters light back early or absorbs it; it
// does not blind the receiver), so the bit is set only by a source that says so.
#include <cstdint>

#include "sistr/sensor/lms_measuring_mode.hpp"

namespace sistr::sensor {

struct LmsFields {
    double a_m = 1.0;  // radius of field A, m (0: off)
    double b_m = 2.0;  // field B
    double c_m = 3.0;  // field C (only the 8 m / 80 m "fields A, B, C" mode sends it)
};

// The fields in the variant's units, and whether dazzle is evaluated.
struct LmsFlagRule {
    double a_units = 0.0;
    double b_units = 0.0;
    double c_units = 0.0;
    bool dazzle = false;
};

// `metres_per_unit`: 0.001 (mm) or 0.01 (cm); `availability`: configuration block C.
LmsFlagRule MakeFlagRule(const LmsFields& fields, double metres_per_unit,
                         std::uint8_t availability);

// The value as sent in `mode`: EncodeRangeForMode's value with the mode's flag bits set by the
// rule above.
std::uint16_t EncodeValueForMode(std::uint16_t source_value, const LmsMeasuringMode& mode,
                                 const LmsFlagRule& rule);

}  // namespace sistr::sensor
