#pragma once
// The pieces of the effect fits (effect_fits.hpp), one file per kind of effect:
// range_effect_fits.cpp, geometry_effect_fits.cpp, smoke_effect_fits.cpp, gantry_effect_fits.cpp,
// and what they share (effect_fit_support.cpp).
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "effect_fits.hpp"

namespace sistr::diagnose {

// Shared.
double ScanNll(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& m);
double Median(std::vector<double> v);
// Residuals (reading - model mean), true ranges and times of readings with a return on both sides
// within 25 cm, outside any smoke (robust starting points for the range effects).
void Residuals(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& m,
               std::vector<double>& e, std::vector<double>& truth, std::vector<double>& t);
Candidate Make(EffectParams params, const FullModel& model, double delta_nll, int parameters);
// Calls fn(measured, true) for each reading of `p` inside `r`'s smoke (its time span and beams),
// measured 0 for no return and true not finite where the model sees nothing.
template <typename Fn>
void ForEachSmokeReading(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& r,
                         Fn&& fn) {
    const ScanObservations& obs = s.Observations();
    const auto beams = static_cast<std::size_t>(obs.beams);
    for (std::size_t j = 0; j < p.scans.size(); ++j) {
        const double t = obs.t[p.scans[j]];
        for (std::size_t b = 0; b < beams; ++b) {
            if (!r.InSmoke(t, static_cast<int>(b), obs.beam_angle_deg[b])) continue;
            fn(obs.measured_m[p.scans[j] * beams + b], p.true_m[j * beams + b]);
        }
    }
}

// Range effects; `base` is the current model's NLL on `p` (the fit subset).
Candidate FitBias(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                  double base);
Candidate FitScaleEffect(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                         double base);
Candidate FitDrift(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                   double base);
Candidate FitNoise(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                   double base);
// A range effect fitted again with everything else held; nullopt for other effects.
std::optional<Candidate> RefitRangeEffect(DiagnoseState& s, const FullModel& cur, Effect effect);

// Geometry effects, on every other scan of the fit subset; `base` is GeometryNll of the current
// model.
double GeometryNll(const DiagnoseState& s, const FullModel& cur, const GeometryParams& g);
Candidate FitLatency(const DiagnoseState& s, const FullModel& cur, double base);
Candidate FitMisalignment(const DiagnoseState& s, const FullModel& cur, double base);
Candidate FitMixedPixels(const DiagnoseState& s, const FullModel& cur, double base);
// pose_latency or mount_misalignment fitted again from where it is (a local fit, no coarse
// search); nullopt for other effects (mixed pixels' step-like likelihood needs its search).
std::optional<Candidate> RefitGeometryEffect(const DiagnoseState& s, const FullModel& cur,
                                             Effect effect);

// The obscurant (from the located regions) and, once it is in the model, the downwash clearing.
std::optional<Candidate> FitObscurant(DiagnoseState& s, const FullModel& cur,
                                      const std::vector<ScanRegionStats>& regions);
std::optional<Candidate> FitDownwash(DiagnoseState& s, const FullModel& cur);

// Gantry effects of one axis not yet `taken`.
std::vector<Candidate> FitAxis(const DiagnoseState& s, const FullModel& cur, int axis,
                               const TakenEffects& taken);

}  // namespace sistr::diagnose
