#pragma once
// Where each beam of each scan would hit the recording's scene (spec sections 1, 2, 4): the
// carriage pose is the encoder pose interpolated at the scan time less any pose latency, the
// sensor sits on the declared mount (times any misalignment), and the first solid surface is
// cast with sensor/'s SceneCaster. Foliage is not cast (it is random) but crossed: the segments
// of each beam inside foliage volumes come back for the likelihood's Poisson mixture.
#include <cstdint>
#include <span>
#include <vector>

#include "sistr/recording/recording.hpp"
#include "sistr/sensor/scene_caster.hpp"

namespace sistr::diagnose {

struct GeometryParams {
    double latency_s = 0.0;                     // pose_latency
    double roll = 0.0, pitch = 0.0, yaw = 0.0;  // mount_misalignment (rad)
    double divergence_rad = 0.0;                // mixed_pixels: footprint averaged when > 0
};

struct FoliageCrossing {
    std::uint32_t sample = 0;  // index into the prediction (scan slot * beams + beam)
    float a = 0.0f, b = 0.0f;  // entry and exit along the beam, m
    float rate = 0.0f;         // hits per m
};

// A mixed pixel (mixed_pixels): its spread under the encoders' noise (with a footprint the range
// moves continuously across a depth edge, by far more than a thin beam's on either side of it),
// the footprint's own sampling error, and the span of ranges its rays saw.
struct MixedPixelSpread {
    std::uint32_t sample = 0;    // index into the prediction
    float sd_m = 0.0f;           // for one encoder sample's noise, as PoseSensitivity's
    float alt_m = 0.0f;          // where the noise makes the return jump (+inf: vanish), its range
    float share = 0.0f;          // and the chance of it; 0 when it never jumps
    float sampling_sd_m = 0.0f;  // the seven rays' estimate of the footprint's mean, its error
    float near_m = 0.0f, far_m = 0.0f;  // the nearest and farthest of its rays that hit
};
struct SpreadRequest {
    double sd_m = 0.0, sd_rad = 0.0;  // one sd of encoder noise
    std::vector<MixedPixelSpread>* out = nullptr;
};

class ScanGeometry {
  public:
    explicit ScanGeometry(
        const recording::Recording& recording);  // the recording must have a scene

    int Beams() const { return beams_; }
    std::size_t Scans() const { return scan_t_.size(); }
    // The carriage pose at the scan: the encoder pose linearly interpolated at t - latency (spec
    // section 2), averaged with itself half a rig sample either side. The average is unbiased at
    // constant speed and halves the encoder noise or better at every fraction between samples;
    // plain interpolation leaves the full noise on a sample and half of it half way between, so a
    // recording whose scans fall on its samples rewards any latency of half a sample.
    Pose CarriageAt(std::size_t scan, double latency_s) const;
    // The variance of that pose's noise over one encoder sample's: 3/8 on a sample, 1/2 half way.
    double InterpolationVariance(std::size_t scan, double latency_s) const;
    // True range of every beam of `scans`, scan slot j, beam b at out[j * beams + b]; +inf when no
    // solid surface lies within reach. Foliage crossings before that surface go to `foliage`;
    // with a footprint, the mixed pixels' spread under the encoder noise to `spread`.
    void Predict(const GeometryParams& params, std::span<const std::uint32_t> scans,
                 std::vector<float>& out, std::vector<FoliageCrossing>* foliage = nullptr,
                 const SpreadRequest* spread = nullptr) const;
    // How much each predicted range moves with the encoders' noise (the scans are taken from the
    // true pose; the prediction uses the noisy encoders): the root sum of squares of the range
    // changes for one sd of each pose component, each capped at 5 cm (an edge is not a slope), for
    // one encoder sample's noise (scale by the root of InterpolationVariance).
    // A beam within one sd of a depth edge may land on the other side: that range goes to
    // `edge_alt_m` (NaN when none) with its share of the perturbations in `edge_share`.
    void PoseSensitivity(const GeometryParams& params, std::span<const std::uint32_t> scans,
                         double sd_m, double sd_rad, std::vector<float>& out,
                         std::vector<float>& edge_alt_m, std::vector<float>& edge_share) const;
    // Spec 6.1's incidence_deg of beams beam0-beam1 of `scan`: the angle (deg) between the beam
    // and the normal of the solid surface it hits, out[beam] (out has every beam); NaN where it
    // hits nothing, where the rays around it do not lie on one plane (an edge, a corner, a wire),
    // and outside beam0-beam1. scan_incidence.cpp.
    void IncidenceDeg(const GeometryParams& params, std::uint32_t scan, int beam0, int beam1,
                      std::vector<float>& out) const;
    bool HasFoliage() const { return !foliage_.empty(); }

  private:
    struct SampleWeight {
        std::size_t sample = 0;
        double weight = 0.0;
    };
    // The encoder samples CarriageAt averages and their weights (at most four, summing to 1).
    std::vector<SampleWeight> Weights(std::size_t scan, double latency_s) const;
    std::vector<double> scan_t_;
    std::vector<double> gantry_t_;
    std::vector<Pose> encoder_;
    recording::SensorInfo sensor_;
    std::vector<Eigen::Vector3d> beam_dirs_s_;  // d_i in S (spec section 1), computed once
    int beams_ = 0;
    double reach_m_ = 0.0;
    sensor::SceneCaster caster_;
    std::vector<recording::SceneFoliage> foliage_;
};

}  // namespace sistr::diagnose
