#pragma once
// Where an emulated LMS200's measurements come from: a function of the scan's time on the run's
// clock. The emulator owns the protocol and the timing; the source owns the physics (the
// measurement model, fed the true carriage pose by whoever runs the experiment).
#include <cstdint>
#include <vector>

#include "sistr/sensor/lms_variant.hpp"

namespace sistr::sensor {

// A beam's outcome as a source gives it: a range in the variant's units (mm or cm), 0 ..
// kScanMaxRange, free of any measuring mode's bit width, or one of the named codes below. The
// device encodes it for its active measuring mode (EncodeRangeForMode): a range the mode cannot
// carry becomes the mode's "above maximum", a code becomes the mode's code. The codes keep the
// reference's 13-bit layout, counted down from the top of 16 bits (8183 = 8191 - 8 -> 0xFFF7),
// so a mode of any width can place them the same distance below its own top.
inline constexpr std::uint16_t kScanAboveMaximum = 0xFFF7;      // no echo within reach (8183)
inline constexpr std::uint16_t kScanChannelError = 0xFFFA;      // 8186
inline constexpr std::uint16_t kScanLowSignalToNoise = 0xFFFB;  // 8187
inline constexpr std::uint16_t kScanOverflow = 0xFFFD;          // 8189
inline constexpr std::uint16_t kScanDazzled = 0xFFFE;           // 8190
inline constexpr std::uint16_t kScanNotValid = 0xFFFF;          // 8191
inline constexpr std::uint16_t kScanMaxRange = kScanAboveMaximum - 1;  // 65.526 m in mm
inline constexpr bool IsScanCode(std::uint16_t value) { return value >= kScanAboveMaximum; }

// One complete scan as the device measured it: beam 0 first (right, -y of the sensor), each
// value a range or a code in the convention above.
struct MeasuredScan {
    double t_s = 0.0;  // run clock: when all its beams were taken (recording format, section 2)
    std::vector<std::uint16_t> values;
};

class ScanSource {
  public:
    virtual ~ScanSource() = default;
    // The scan taken at t_s (s on the run's clock). May block until the source can answer
    // (e.g. until the carriage pose at t_s is known); returns false when the run is over and no
    // further scans will come.
    virtual bool Measure(double t_s, const LmsVariant& variant, MeasuredScan& scan) = 0;
};

}  // namespace sistr::sensor
