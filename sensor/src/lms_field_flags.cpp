// Field and dazzle bits of the emulated measured values (lms_field_flags.hpp).
#include "sistr/sensor/lms_field_flags.hpp"

#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/scan_source.hpp"

namespace sistr::sensor {

LmsFlagRule MakeFlagRule(const LmsFields& fields, double metres_per_unit,
                         std::uint8_t availability) {
    LmsFlagRule rule;
    rule.a_units = fields.a_m / metres_per_unit;
    rule.b_units = fields.b_m / metres_per_unit;
    rule.c_units = fields.c_m / metres_per_unit;
    rule.dazzle = (availability & kLmsAvailabilityDazzleNoEffect) == 0;
    return rule;
}

std::uint16_t EncodeValueForMode(std::uint16_t source_value, const LmsMeasuringMode& mode,
                                 const LmsFlagRule& rule) {
    std::uint16_t flags = 0;
    // Only a range the mode sends as a range lies in a field ("above maximum" lies in none).
    if (!IsScanCode(source_value) && source_value <= mode.MaxRange()) {
        const double r = source_value;
        if (r < rule.a_units) flags |= mode.field_a_bit;
        if (r < rule.b_units) flags |= mode.field_b_bit;
        if (r < rule.c_units) flags |= mode.field_c_bit;
    } else if (source_value == kScanDazzled && rule.dazzle) {
        flags |= mode.dazzle_bit;
    }
    return static_cast<std::uint16_t>(EncodeRangeForMode(source_value, mode) | flags);
}

}  // namespace sistr::sensor
