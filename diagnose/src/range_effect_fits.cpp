// Part of the effect fits (effect_fits.hpp): the range effects (bias, scale, drift, noise), on the
// fit subset's prediction.
#include <algorithm>
#include <cmath>
#include <limits>

#include "continuous_fit.hpp"
#include "effect_fit_parts.hpp"

namespace sistr::diagnose {

namespace {

// A range effect of one parameter: `field` of the range model fitted from `start`, reported as
// `param` of its parameter struct (JSON key `key`).
template <class Params>
Candidate FitRangeParameter(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                            double base, double RangeModel::*field, double Params::*param,
                            const char* key, double start, double step) {
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            RangeModel r = cur.range;
            r.*field = x[0];
            return ScanNll(s, p, r);
        },
        {start}, {step}, s.FitScale());
    FullModel m = cur;
    m.range.*field = fit.x[0];
    Params fitted;
    fitted.*param = fit.x[0];
    Candidate c = Make(fitted, m, (fit.nll - base) * s.FitScale(), 1);
    c.stderr_[key] = fit.stderr_[0];
    return c;
}

}  // namespace

Candidate FitBias(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                  double base) {
    std::vector<double> e, truth, t;
    Residuals(s, p, cur.range, e, truth, t);
    return FitRangeParameter(s, p, cur, base, &RangeModel::bias_m, &RangeBiasParams::bias_m,
                             "bias_m", cur.range.bias_m + Median(e), 0.002);
}

Candidate FitScaleEffect(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                         double base) {
    std::vector<double> e, truth, t, ratio;
    Residuals(s, p, cur.range, e, truth, t);
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (truth[i] > 0.3) ratio.push_back(e[i] / truth[i]);
    }
    return FitRangeParameter(s, p, cur, base, &RangeModel::scale, &RangeScaleParams::scale, "scale",
                             cur.range.scale + Median(ratio), 0.001);
}

Candidate FitDrift(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                   double base) {
    // The coarse start fits the whole drift, so its residuals are taken without the current one
    // (a refit starts from all the drift there is, not from what the last fit left over).
    RangeModel without_drift = cur.range;
    without_drift.drift_amplitude_m = 0.0;
    std::vector<double> e, truth, t;
    Residuals(s, p, without_drift, e, truth, t);
    // Coarse start: for each time constant, the amplitude by least squares on exp(-t / tau).
    double best_tau = 10.0, best_amp = 0.0, best_sse = std::numeric_limits<double>::infinity();
    for (double tau : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0}) {
        double num = 0.0, den = 0.0;
        for (std::size_t i = 0; i < e.size(); ++i) {
            const double w = std::exp(-t[i] / tau);
            num += w * e[i];
            den += w * w;
        }
        const double amp = den > 0 ? num / den : 0.0;
        double sse = 0.0;
        for (std::size_t i = 0; i < e.size(); ++i)
            sse += std::pow(e[i] - amp * std::exp(-t[i] / tau), 2);
        if (sse < best_sse) {
            best_sse = sse;
            best_tau = tau;
            best_amp = amp;
        }
    }
    FullModel m = cur;
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            RangeModel r = cur.range;
            r.drift_amplitude_m = x[0];
            r.drift_time_constant_s = std::exp(x[1]);
            return ScanNll(s, p, r);
        },
        {best_amp, std::log(best_tau)}, {0.002, 0.05}, s.FitScale());
    m.range.drift_amplitude_m = fit.x[0];
    m.range.drift_time_constant_s = std::exp(fit.x[1]);
    Candidate c = Make(WarmupDriftParams{fit.x[0], m.range.drift_time_constant_s}, m,
                       (fit.nll - base) * s.FitScale(), 2);
    c.stderr_["amplitude_m"] = fit.stderr_[0];
    c.stderr_["time_constant_s"] = fit.stderr_[1] * m.range.drift_time_constant_s;
    return c;
}

Candidate FitNoise(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur,
                   double base) {
    std::vector<double> e, truth, t;
    Residuals(s, p, cur.range, e, truth, t);
    for (double& v : e) v = std::abs(v);
    const double start = std::max(1e-4, 1.4826 * Median(e));
    FullModel m = cur;
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            RangeModel r = cur.range;
            r.sd_m = std::exp(x[0]);
            return ScanNll(s, p, r);
        },
        {std::log(start)}, {0.01}, s.FitScale());
    m.range.sd_m = std::exp(fit.x[0]);
    Candidate c = Make(NoiseLevelParams{m.range.sd_m}, m, (fit.nll - base) * s.FitScale(), 1);
    c.stderr_["sd_m"] = fit.stderr_[0] * m.range.sd_m;
    return c;
}

std::optional<Candidate> RefitRangeEffect(DiagnoseState& s, const FullModel& cur, Effect effect) {
    if (effect != Effect::kRangeBias && effect != Effect::kRangeScale &&
        effect != Effect::kWarmupDrift && effect != Effect::kNoiseLevel)
        return std::nullopt;
    const ScanPrediction fit = s.Predict(cur.geometry, s.FitScans());
    const double base = ScanNll(s, fit, cur.range);
    if (effect == Effect::kRangeBias) return FitBias(s, fit, cur, base);
    if (effect == Effect::kRangeScale) return FitScaleEffect(s, fit, cur, base);
    if (effect == Effect::kWarmupDrift) return FitDrift(s, fit, cur, base);
    return FitNoise(s, fit, cur, base);
}

}  // namespace sistr::diagnose
