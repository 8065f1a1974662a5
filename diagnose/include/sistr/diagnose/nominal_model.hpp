#pragma once
// The nominal model `sistr diagnose` compares a recording against (spec section 5), and every
// threshold it decides with. The values have one home, experiments/models/nominal.yaml: that
// file is compiled into the library and read by BuiltInNominalModel(); a file of the same form
// given with --model replaces its keys one by one. Each field is named after its key (the
// comments in nominal.yaml say what each decides); the structs hold no defaults of their own.
#include <array>
#include <filesystem>

namespace sistr::diagnose {

struct NominalModel {
    double range_sd_m = 0.0;                // range.sd_m
    double range_bias_m = 0.0;              // range.bias_m
    double encoder_sd_m = 0.0;              // gantry.encoder_sd_m
    double encoder_sd_rad = 0.0;            // gantry.encoder_sd_rad
    std::array<double, 3> min_speed_mps{};  // gantry.min_speed_mps: x, y, z
    // diagnose.*
    double min_duration_s = 0.0;
    int min_scans = 0;
    double outlier_fraction = 0.0;
    double min_delta_bic = 0.0;
    int max_effects = 0;
    int candidates_tried = 0;
    // diagnose.min_effect: the smallest effect diagnose names.
    struct MinEffect {
        double bias_m = 0.0;
        double scale = 0.0;
        double drift_amplitude_m = 0.0;
        double drift_time_constant_fraction = 0.0;
        double noise_ratio = 0.0;  // |sd / nominal - 1|
        double latency_s = 0.0;
        double misalignment_rad = 0.0;
        double divergence_rad = 0.0;
        double lag_time_constant_s = 0.0;
        double speed_ratio = 0.0;
        double stiction_margin_mps = 0.0;
        double half_angle_deg = 0.0;
        double empirical_rms_m = 0.0;  // spec 6.1's fitted term, its rms over the region
        bool operator==(const MinEffect&) const = default;
    } min_effect;
    // diagnose.locate: where a recording departs.
    struct Locate {
        int block_beams = 0;
        double block_s = 0.0;
        int block_min_scans = 0;
        double improbable_nll = 0.0;
        double improbable_rate = 0.0;
        int min_improbable = 0;
        double sigmas = 0.0;
        double spread_ratio = 0.0;
        int min_residuals = 0;
        int min_blocks = 0;
        int overwhelming_ratio = 0;
        double short_sigmas = 0.0;
        double short_fraction = 0.0;
        double gantry_window_s = 0.0;
        double gantry_sigmas = 0.0;
        int gantry_min_beyond = 0;
        double gantry_join_s = 0.0;
        bool operator==(const Locate&) const = default;
    } locate;
    // diagnose.search: the ranges the effects' searches cover.
    struct Search {
        double smoke_min_fraction = 0.0;
        double smoke_margin_s = 0.0;
        double latency_s = 0.0;
        double misalignment_rad = 0.0;
        double lag_min_s = 0.0;
        double lag_max_s = 0.0;
        double velocity_min = 0.0;
        double velocity_over_command = 0.0;
        bool operator==(const Search&) const = default;
    } search;
    // diagnose.mixed_pixels: when the straddling beams show a footprint.
    struct MixedPixels {
        double min_between_share = 0.0;
        double between_margin_sd = 0.0;
        double chance_factor = 0.0;
        double chance_extra = 0.0;
        bool operator==(const MixedPixels&) const = default;
    } mixed_pixels;
    // diagnose.empirical: when an unexplained region's residual is modelled (spec 6.1).
    struct Empirical {
        double min_explained_fraction = 0.0;
        bool operator==(const Empirical&) const = default;
    } empirical;
    // diagnose.identify: when the recording can show an effect at all (issue 22 part 1; the
    // gates of docs/diagnose.md section 4b).
    struct Identify {
        double noise_max_explained_fraction = 0.0;  // noise_level: the residual is noise
        double shape_max_excess_fraction = 0.0;     // bias, scale, drift: the form fits the shape
        double mount_max_explained_fraction = 0.0;  // mount: nothing left on incidence or range
        double latency_moved_sigmas = 0.0;          // pose_latency: a prediction visibly moved
        int latency_min_moved = 0;                  //   in this many samples of the fit subset
        double latency_motion_window_s = 0.0;       //   at scans where the encoders move
        double latency_motion_sigmas = 0.0;         //   by this many sd over the latency's span
        double edge_step_m = 0.0;                   // mixed_pixels: a depth edge under a beam
        int mixed_min_edge_beams = 0;               //   under this many straddling beams
        double mixed_max_edge_asymmetry = 0.0;      //   misread alike on both sides of the scan
        double mixed_edge_asymmetry_sigmas = 0.0;   //   (a larger asymmetry this significant fails)
        double smoke_min_shortfall = 0.0;           // obscurant: short returns this share short
        double stiction_max_moved_fraction = 0.0;   // stiction: the encoders still there
        double stiction_min_sigmas = 0.0;           //   where the band's motion is this visible
        bool operator==(const Identify&) const = default;
    } identify;
    std::filesystem::path file;  // where it was read from; empty: the built-in model
    bool operator==(const NominalModel&) const = default;
};

// The committed experiments/models/nominal.yaml, as compiled into the library (every key).
const NominalModel& BuiltInNominalModel();

// The built-in model with the keys of `file` read over it; errors name file, line, key and the
// expected form (an unknown key among them).
NominalModel LoadNominalModel(const std::filesystem::path& file);

}  // namespace sistr::diagnose
