#pragma once
// The likelihood of each reading of scans.csv under a range model: the nominal one of spec
// section 5 (true range + Gaussian noise, rounded half-up to the unit, beyond max_range a
// no-return) plus the range effects of section 6, composed as
//   measured = (1 + scale) * true + bias + drift(t) + empirical terms + noise,
// and, inside an obscurant's span, the smoke's outcomes (the target seen, a volume return, or
// nothing). No-returns and short returns are outcomes with probabilities, not numbers; a small
// outlier fraction keeps an isolated odd reading from dominating.
#include <cmath>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "scan_geometry.hpp"
#include "sistr/diagnose/nominal_model.hpp"

namespace sistr::diagnose {

struct ScanObservations {
    int beams = 0;
    double unit_m = 0.001;
    double max_range_m = 8.0;
    std::vector<double> t;               // per scan
    std::vector<float> measured_m;       // per sample; 0 = no return
    std::vector<double> beam_angle_deg;  // per beam, phi_i
};

// Spec 6.1's empirical term: a fitted offset added to the mean range of the returns of scans
// [first_scan, last_scan), beams beam0-beam1 (empirical_fit.hpp makes it).
struct RangeOffsetTerm {
    std::uint32_t first_scan = 0, last_scan = 0;
    int beam0 = 0, beam1 = 0;
    std::vector<float> offset_m;  // (scan - first_scan) * (beam1 - beam0 + 1) + beam - beam0

    bool Covers(std::size_t scan) const { return scan >= first_scan && scan < last_scan; }
    double At(std::size_t scan, int beam) const {
        if (!Covers(scan) || beam < beam0 || beam > beam1) return 0.0;
        return offset_m[(scan - first_scan) * static_cast<std::size_t>(beam1 - beam0 + 1) +
                        static_cast<std::size_t>(beam - beam0)];
    }
};

struct RangeModel {
    double sd_m = 0.0111;
    double bias_m = 0.0;
    double scale = 0.0;
    double drift_amplitude_m = 0.0, drift_time_constant_s = 10.0;
    bool obscurant = false;
    double visibility_m = 15.0;
    double t0 = 0.0, t1 = 0.0;
    int beam0 = 0, beam1 = 0;
    double smoke_mean_m = 1.0, smoke_sd_m = 0.05;  // where volume returns come from
    double smoke_return_share = 0.5;     // of the beams that lose the target: a volume return
    double clear_half_angle_deg = -1.0;  // downwash_clearing: < 0 none
    double outlier_fraction = 1e-4;
    // The empirical terms accepted (shared: a model is copied at every fit's evaluation).
    std::vector<std::shared_ptr<const RangeOffsetTerm>> offsets;

    double Offset(std::size_t scan, int beam) const {
        double sum = 0.0;
        for (const auto& term : offsets) sum += term->At(scan, beam);
        return sum;
    }

    bool InSmoke(double t, int beam, double beam_angle_deg) const {
        return obscurant && t >= t0 && t <= t1 && beam >= beam0 && beam <= beam1 &&
               !(clear_half_angle_deg >= 0.0 &&
                 std::abs(beam_angle_deg - 90.0) <= clear_half_angle_deg);
    }
    double Mean(double true_m, double t) const { return MeanWithDrift(true_m, Drift(t)); }
    // Mean's warm-up drift at t, the same for every beam of a scan: one exp a scan, not a beam.
    double Drift(double t) const {
        return drift_amplitude_m * std::exp(-t / drift_time_constant_s);
    }
    double MeanWithDrift(double true_m, double drift_m) const {
        return (1.0 + scale) * true_m + bias_m + drift_m;
    }
};

// A set of scans (slots into `scans`) with their predicted true ranges and foliage crossings.
struct ScanPrediction {
    std::vector<std::uint32_t> scans;
    std::vector<float> true_m;
    std::vector<float> pose_sd_m;  // per sample: the range's spread from encoder noise (and a mixed
                                   // pixel's sampling error)
    std::vector<float> edge_alt_m;         // per sample: the range across a nearby edge (NaN none)
    std::vector<float> edge_share;         // per sample: the chance the beam was across it
    std::vector<FoliageCrossing> foliage;  // sorted by sample
    std::vector<MixedPixelSpread> mixed;   // with a footprint: the beams straddling a depth edge
};

struct ScanScore {
    double nll = 0.0;  // sum over samples, -log density (per m) or probability
    std::size_t n = 0;
    double sum_sq = 0.0;  // residuals of readings the model attributes to the target
    std::size_t n_residual = 0;
};

// Per-sample results when asked: nll and residual (m, scaled to the model's range noise sd_m: the
// residual over the sample's total sd, times sd_m; NaN where either side has no return).
ScanScore ScoreScans(const ScanObservations& obs, const ScanPrediction& prediction,
                     const RangeModel& model, std::vector<float>* sample_nll = nullptr,
                     std::vector<float>* residual_m = nullptr);

}  // namespace sistr::diagnose
