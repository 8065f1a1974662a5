// Part of the effect fits (effect_fits.hpp): what every fit shares.
#include <algorithm>
#include <cmath>
#include <limits>

#include "continuous_fit.hpp"
#include "effect_fit_parts.hpp"
#include "sistr/core/statistics.hpp"

namespace sistr::diagnose {

double ScanNll(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& m) {
    return ScoreScans(s.Observations(), p, m).nll;
}

double Median(std::vector<double> v) { return v.empty() ? 0.0 : sistr::Median(std::move(v)); }

// Residuals (reading - model mean) and true ranges of readings with a return on both sides
// within 5 sd (robust starting points for the range effects).
void Residuals(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& m,
               std::vector<double>& e, std::vector<double>& truth, std::vector<double>& t) {
    const auto beams = static_cast<std::size_t>(s.Observations().beams);
    for (std::size_t j = 0; j < p.scans.size(); ++j) {
        const double time = s.Observations().t[p.scans[j]];
        for (std::size_t b = 0; b < beams; ++b) {
            const float r = s.Observations().measured_m[p.scans[j] * beams + b];
            const float tr = p.true_m[j * beams + b];
            if (r <= 0.0f || !std::isfinite(tr) ||
                m.InSmoke(time, static_cast<int>(b), s.Observations().beam_angle_deg[b]))
                continue;
            const double d = r - m.Mean(tr, time) - m.Offset(p.scans[j], static_cast<int>(b));
            if (std::abs(d) > 0.25) continue;
            e.push_back(d);
            truth.push_back(tr);
            t.push_back(time);
        }
    }
}

Candidate Make(EffectParams params, const FullModel& model, double delta_nll, int parameters) {
    Candidate c;
    c.params = std::move(params);
    c.model = model;
    c.delta_nll = delta_nll;
    c.parameters = parameters;
    return c;
}

}  // namespace sistr::diagnose
