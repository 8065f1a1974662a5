// The measuring modes' value layouts (lms_measuring_mode.hpp).
#include "sistr/sensor/lms_measuring_mode.hpp"

#include <array>

#include "sistr/sensor/lms_messages.hpp"
#include "sistr/sensor/scan_source.hpp"

namespace sistr::sensor {
namespace {

// sicktoolbox _extractSickMeasurementValues: the range mask and the flag bits of each mode
// (0x00: bit 13 field A, 14 field B, 15 dazzle, as the reference's "Measured values" has them;
// 0x02: 13 A, 14 B, 15 C; 0x04: 14 A, 15 B; 0x06: 15 A).
constexpr std::array<LmsMeasuringMode, 8> kModes{{
    {0x00, 13, 0xE000, "8 m / 80 m; fields A, B and dazzle", 0x2000, 0x4000, 0, 0x8000},
    {0x01, 13, 0xE000, "8 m / 80 m; reflector bits in 8 levels"},
    {0x02, 13, 0xE000, "8 m / 80 m; fields A, B and C", 0x2000, 0x4000, 0x8000, 0},
    {0x03, 14, 0xC000, "16 m; reflector bits in 4 levels"},
    {0x04, 14, 0xC000, "16 m; fields A and B", 0x4000, 0x8000, 0, 0},
    {0x05, 15, 0x8000, "32 m; reflector bit in 2 levels"},
    {0x06, 15, 0x8000, "32 m; field A", 0x8000, 0, 0, 0},
    {0x0F, 16, 0x0000, "32 m; immediate, no flags"},
}};

}  // namespace

const LmsMeasuringMode* FindMeasuringMode(std::uint8_t code) {
    for (const LmsMeasuringMode& mode : kModes) {
        if (mode.code == code) return &mode;
    }
    return nullptr;
}

std::string DescribeMeasuringMode(std::uint8_t code) {
    static constexpr char kHex[] = "0123456789ABCDEF";
    std::string text = "0x";
    text += kHex[code >> 4];
    text += kHex[code & 0xF];
    const LmsMeasuringMode* mode = FindMeasuringMode(code);
    if (mode == nullptr) return text + " (unknown)";
    return text + " (" + mode->name + ", ranges to " + std::to_string(mode->MaxRange()) + " units)";
}

std::uint16_t EncodeRangeForMode(std::uint16_t source_value, const LmsMeasuringMode& mode) {
    if (IsScanCode(source_value)) {
        // kScanAboveMaximum -> AboveMaximum(), kScanNotValid -> RangeMask(), and so on.
        return static_cast<std::uint16_t>(mode.RangeMask() - (kScanNotValid - source_value));
    }
    return source_value > mode.MaxRange() ? mode.AboveMaximum() : source_value;
}

std::uint16_t RecordedRange(std::uint16_t value, std::uint8_t measuring_mode) {
    const LmsMeasuringMode* mode = FindMeasuringMode(measuring_mode);
    if (mode == nullptr) mode = FindMeasuringMode(kLmsMeasuring8m80m);
    const auto range = static_cast<std::uint16_t>(value & mode->RangeMask());
    return range >= mode->AboveMaximum() ? std::uint16_t{0} : range;
}

}  // namespace sistr::sensor
