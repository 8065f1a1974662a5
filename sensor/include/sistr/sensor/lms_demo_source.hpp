#pragma once
// A built-in scan source for the standalone emulator: a downward-looking sensor height_m above
// a flat floor. Beam at angle a from the middle beam: range = height_m / cos(a), plus clear-air
// Gaussian noise (sd 0.0111 m, spec section 5), rounded half-up to the unit; beyond what the
// unit can report in its units (32.758 m in mm, the 32 m modes; 81 m in cm: reference) or at
// |a| >= 90 deg "above maximum" (kScanAboveMaximum). The device cuts a range its measuring
// mode cannot carry (8 m mode in mm: beyond 8.182 m) to that mode's "above maximum".
#include <cstdint>
#include <random>

#include "sistr/sensor/scan_source.hpp"

namespace sistr::sensor {

class LmsDemoSource : public ScanSource {
  public:
    explicit LmsDemoSource(double height_m = 2.0, std::uint64_t seed = 1,
                           double noise_sd_m = 0.0111);
    bool Measure(double t_s, const LmsVariant& variant, MeasuredScan& scan) override;

  private:
    double height_m_;
    double noise_sd_m_;
    std::mt19937_64 rng_;
};

}  // namespace sistr::sensor
