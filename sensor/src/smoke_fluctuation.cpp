#include "sistr/sensor/smoke_fluctuation.hpp"

#include <cmath>
#include <vector>

#include "library_normal.hpp"
#include "sistr/core/error.hpp"

namespace sistr::sensor {

void ApplySmokeFluctuation(const SmokeFluctuationConfig& config,
                           std::span<const double> unit_normals, ExtinctionProfile& profile) {
    if (!(config.log_sd >= 0.0) || !(config.correlation_length_m > 0.0)) {
        throw Error("SmokeFluctuation: need log_sd >= 0 and correlation_length_m > 0");
    }
    const std::size_t cells = profile.extinction_per_m.size();
    if (unit_normals.size() < cells) {
        throw Error("SmokeFluctuation: fewer unit normals than profile cells");
    }
    if (config.log_sd == 0.0 || cells == 0) return;
    const double rho = std::exp(-profile.step_m / config.correlation_length_m);
    const double innovation_sd = std::sqrt(1.0 - rho * rho);
    const double sigma = config.log_sd;
    double z = unit_normals[0];
    for (std::size_t i = 0; i < cells; ++i) {
        if (i > 0) z = rho * z + innovation_sd * unit_normals[i];
        profile.extinction_per_m[i] *= std::exp(sigma * z - 0.5 * sigma * sigma);
    }
}

void ApplySmokeFluctuation(const SmokeFluctuationConfig& config, std::mt19937_64& rng,
                           ExtinctionProfile& profile) {
    LibraryNormal unit_normal;
    std::vector<double> normals(profile.extinction_per_m.size());
    for (double& e : normals) e = unit_normal(rng);
    ApplySmokeFluctuation(config, normals, profile);
}

}  // namespace sistr::sensor
