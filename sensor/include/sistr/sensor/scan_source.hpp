#pragma once
// Where an emulated LMS200's measurements come from: a function of the scan's time on the run's
// clock. The emulator owns the protocol and the timing; the source owns the physics (the
// measurement model, fed the true carriage pose by whoever runs the experiment).
#include <cstdint>
#include <vector>

#include "sistr/sensor/lms_variant.hpp"

namespace sistr::sensor {

// One complete scan as the device measured it: ranges in the variant's units, beam 0 first
// (right, -y of the sensor), with the LMS200's special codes for no return (8183 above maximum
// range, 8186-8191 errors) already applied.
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
