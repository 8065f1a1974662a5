#pragma once
// The nominal model `sistr diagnose` compares a recording against (spec section 5), and the
// thresholds it decides with. experiments/models/nominal.yaml documents the same values; a
// file of that form given with --model replaces them key by key.
#include <array>
#include <filesystem>

namespace sistr::diagnose {

struct NominalModel {
    double range_sd_m = 0.0111;
    double range_bias_m = 0.0;
    double encoder_sd_m = 0.001;
    double encoder_sd_rad = 0.001;
    std::array<double, 3> min_speed_mps{0.012, 0.019, 0.021};  // x, y, z
    std::array<double, 3> max_speed_mps{0.61, 0.61, 0.61};
    double outlier_fraction = 1e-4;
    double min_delta_bic = -100.0;
    int max_effects = 4;
    // The smallest effect diagnose names: below these a BIC gain is model detail, not physics.
    struct MinEffect {
        double bias_m = 0.003;
        double scale = 0.001;
        double drift_amplitude_m = 0.005;
        double noise_ratio = 0.1;          // |sd / nominal - 1|
        double latency_s = 0.012;          // more than one 100 Hz rig sample
        double misalignment_rad = 0.0035;  // 0.2 deg
        double divergence_rad = 0.002;
        double lag_time_constant_s = 0.02;
        double speed_ratio = 0.1;  // velocity_limit below, stiction above, by this fraction
        double half_angle_deg = 2.0;
    } min_effect;
    std::filesystem::path file;  // where it was read from; empty: the built-in values
};

// Reads a model file; errors name file, line, key and the expected form.
NominalModel LoadNominalModel(const std::filesystem::path& file);

}  // namespace sistr::diagnose
