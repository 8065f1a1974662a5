#include "sistr/sensor/lms_demo_source.hpp"

#include <cmath>

#include "sistr/sensor/lms_messages.hpp"

namespace sistr::sensor {

LmsDemoSource::LmsDemoSource(double height_m, std::uint64_t seed, double noise_sd_m)
    : height_m_(height_m), noise_sd_m_(noise_sd_m), rng_(seed) {}

bool LmsDemoSource::Measure(double t_s, const LmsVariant& variant, MeasuredScan& scan) {
    const int n = variant.BeamCount();
    const double max_range_m = variant.millimetres ? 32.758 : 81.0;
    std::normal_distribution<double> noise(0.0, noise_sd_m_);
    scan.t_s = t_s;
    scan.values.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double angle_rad = (i - (n - 1) / 2.0) * variant.ResolutionDeg() * M_PI / 180.0;
        const double c = std::cos(angle_rad);
        const double range_m = c > 1e-9 ? height_m_ / c + noise(rng_) : INFINITY;
        std::uint16_t value = kScanAboveMaximum;
        if (range_m <= max_range_m) {
            value = static_cast<std::uint16_t>(
                std::floor(std::max(0.0, range_m) / variant.MetresPerUnit() + 0.5));
        }
        scan.values[static_cast<std::size_t>(i)] = value;
    }
    return true;
}

}  // namespace sistr::sensor
