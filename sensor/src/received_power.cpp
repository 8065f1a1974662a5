#include "sistr/sensor/received_power.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sistr/core/error.hpp"
#include "sistr/sensor/extinction.hpp"

namespace sistr::sensor {
namespace {

// The soft return as weighted scatterer cells: h_i = beta_i xi(r_i) exp(-2 tau(r_i)) / r_i^2 dr.
// With sin^2(x) = (1 - cos 2x) / 2 the return at receive range R over the cells in its window
// [R - c tau_H, R] is (S0 - cos(kR) Sc - sin(kR) Ss) / 2, k = 2 pi / (c tau_H): prefix sums of
// h, h cos(k r), h sin(k r) give every R in O(1).
struct Scatterers {
    std::vector<double> range_m;
    std::vector<double> sum0, sum_cos, sum_sin;  // prefix sums, size n + 1
};

// cos(k r) and sin(k r) along the uniform grid r = r0 + i dr, one rotation by k dr a step: the
// scatterer sums and the peak search need them at every cell, and calling sincos there was a
// third of a smoke simulation. Taken exactly every kExactEvery steps, which keeps the rotation's
// rounding below 1e-13.
class GridPhasor {
  public:
    GridPhasor(double k, double r0, double dr)
        : k_(k), r0_(r0), dr_(dr), step_cos_(std::cos(k * dr)), step_sin_(std::sin(k * dr)) {
        Exact();
    }
    double Cos() const { return cos_; }
    double Sin() const { return sin_; }
    void Next() {
        if (++i_ % kExactEvery == 0) return Exact();
        const double c = cos_ * step_cos_ - sin_ * step_sin_;
        sin_ = sin_ * step_cos_ + cos_ * step_sin_;
        cos_ = c;
    }

  private:
    static constexpr std::size_t kExactEvery = 256;
    void Exact() {
        const double r = r0_ + static_cast<double>(i_) * dr_;
        cos_ = std::cos(k_ * r);
        sin_ = std::sin(k_ * r);
    }
    double k_, r0_, dr_, step_cos_, step_sin_;
    std::size_t i_ = 0;
    double cos_ = 1.0, sin_ = 0.0;
};

Scatterers BuildScatterers(const ReceivedPowerModel& model, const ExtinctionProfile& profile,
                           double target_range_m) {
    const ReceivedPowerConfig& config = model.Config();
    const double k = 2.0 * M_PI / model.PulseLengthM();
    const double beta_per_alpha =
        config.backscatter_times_mor_per_sr / -std::log(kKoschmiederContrast2Percent);
    const double r1 = config.overlap_full_range_m - config.overlap_ramp_m;
    Scatterers s;
    s.sum0.push_back(0.0);
    s.sum_cos.push_back(0.0);
    s.sum_sin.push_back(0.0);
    double tau = 0.0;
    const double dr = profile.step_m;
    GridPhasor phase(k, profile.CellMidRangeM(0), dr);
    for (std::size_t i = 0; i < profile.extinction_per_m.size(); ++i) {
        if (i > 0) phase.Next();
        const double alpha = profile.extinction_per_m[i];
        const double r = profile.CellMidRangeM(i);
        const double tau_mid = tau + 0.5 * alpha * dr;
        tau += alpha * dr;
        if (r >= target_range_m) break;
        if (r <= r1 || alpha == 0.0) continue;
        const double h =
            beta_per_alpha * alpha * model.Overlap(r) * std::exp(-2.0 * tau_mid) / (r * r) * dr;
        s.range_m.push_back(r);
        s.sum0.push_back(s.sum0.back() + h);
        s.sum_cos.push_back(s.sum_cos.back() + h * phase.Cos());
        s.sum_sin.push_back(s.sum_sin.back() + h * phase.Sin());
    }
    return s;
}

struct Window {
    double s0 = 0.0, sc = 0.0, ss = 0.0;
};

Window WindowAt(const Scatterers& s, double receive_range_m, double pulse_length_m) {
    const auto lo = static_cast<std::size_t>(
        std::lower_bound(s.range_m.begin(), s.range_m.end(), receive_range_m - pulse_length_m) -
        s.range_m.begin());
    const auto hi = static_cast<std::size_t>(
        std::upper_bound(s.range_m.begin(), s.range_m.end(), receive_range_m) - s.range_m.begin());
    if (hi <= lo) return {};
    return {s.sum0[hi] - s.sum0[lo], s.sum_cos[hi] - s.sum_cos[lo], s.sum_sin[hi] - s.sum_sin[lo]};
}

double PowerOf(const Window& w, double cos_kr, double sin_kr) {
    return 0.5 * (w.s0 - cos_kr * w.sc - sin_kr * w.ss);
}

double PowerAt(const Window& w, double k, double receive_range_m) {
    return PowerOf(w, std::cos(k * receive_range_m), std::sin(k * receive_range_m));
}

}  // namespace

ReceivedPowerModel::ReceivedPowerModel(ReceivedPowerConfig config) : config_(config) {
    if (!(config_.pulse_half_width_s > 0.0) || !(config_.overlap_ramp_m > 0.0) ||
        !(config_.overlap_full_range_m - config_.overlap_ramp_m >= 0.0) ||
        !(config_.backscatter_times_mor_per_sr >= 0.0)) {
        throw Error(
            "ReceivedPowerModel: need tau_H > 0, ramp > 0, r1 = r2 - ramp >= 0, beta*MOR >= 0");
    }
}

double ReceivedPowerModel::PulseLengthM() const {
    return kSpeedOfLightMPerS * config_.pulse_half_width_s;
}

double ReceivedPowerModel::Overlap(double range_m) const {
    const double r1 = config_.overlap_full_range_m - config_.overlap_ramp_m;
    return std::clamp((range_m - r1) / config_.overlap_ramp_m, 0.0, 1.0);
}

double ReceivedPowerModel::ClearHardEchoPower(double target_range_m, double reflectivity) const {
    return reflectivity / M_PI * Overlap(target_range_m) / (target_range_m * target_range_m);
}

EchoPeak ReceivedPowerModel::HardEcho(const ExtinctionProfile& profile, double target_range_m,
                                      double reflectivity) const {
    return {target_range_m, ClearHardEchoPower(target_range_m, reflectivity) *
                                std::exp(-2.0 * profile.OpticalDepth(target_range_m))};
}

double ReceivedPowerModel::SoftPower(const ExtinctionProfile& profile, double target_range_m,
                                     double echo_range_m) const {
    const Scatterers s = BuildScatterers(*this, profile, target_range_m);
    const double receive_range_m = echo_range_m + 0.5 * PulseLengthM();
    return PowerAt(WindowAt(s, receive_range_m, PulseLengthM()), 2.0 * M_PI / PulseLengthM(),
                   receive_range_m);
}

EchoPeak ReceivedPowerModel::SoftPeak(const ExtinctionProfile& profile,
                                      double target_range_m) const {
    const Scatterers s = BuildScatterers(*this, profile, target_range_m);
    if (s.range_m.empty()) return {};
    const double length_m = PulseLengthM();
    const double k = 2.0 * M_PI / length_m;
    const double dr = profile.step_m;
    // Grid search over receive range (the window's ends only move forward), then the exact
    // sinusoid vertex of the best window.
    const std::size_t n = s.range_m.size();
    std::size_t lo = 0, hi = 0;
    double best_r = s.range_m.front();
    double best_p = -1.0;
    const auto steps = static_cast<std::size_t>((s.range_m.back() + length_m - best_r) / dr) + 1;
    GridPhasor grid(k, s.range_m.front(), dr);
    for (std::size_t j = 0; j <= steps; ++j, grid.Next()) {
        const double r = s.range_m.front() + static_cast<double>(j) * dr;
        while (hi < n && s.range_m[hi] <= r) ++hi;
        while (lo < hi && s.range_m[lo] < r - length_m) ++lo;
        const Window w{s.sum0[hi] - s.sum0[lo], s.sum_cos[hi] - s.sum_cos[lo],
                       s.sum_sin[hi] - s.sum_sin[lo]};
        const double p = PowerOf(w, grid.Cos(), grid.Sin());
        if (p > best_p) {
            best_p = p;
            best_r = r;
        }
    }
    const Window w = WindowAt(s, best_r, length_m);
    // -(Sc cos kR + Ss sin kR) = -A cos(kR - phi) is largest at kR = phi + pi (mod 2 pi).
    const double phase = std::atan2(w.ss, w.sc) + M_PI;
    double vertex_r = phase / k;
    vertex_r += length_m * std::round((best_r - vertex_r) / length_m);
    vertex_r = std::clamp(vertex_r, best_r - dr, best_r + dr);
    const double vertex_p = PowerAt(w, k, vertex_r);
    if (vertex_p >= best_p) return {vertex_r - 0.5 * length_m, vertex_p};
    return {best_r - 0.5 * length_m, best_p};
}

}  // namespace sistr::sensor
