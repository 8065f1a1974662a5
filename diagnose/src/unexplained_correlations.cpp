// What an unexplained region's residuals go with: Pearson correlations with the range, the beam's
// angle, the carriage's speed and the time.
#include "unexplained_correlations.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace sistr::diagnose {

std::map<std::string, double> Correlations(DiagnoseState& s, const FullModel& model,
                                           const std::vector<float>& residual_m,
                                           const DiagnosisRegion& r) {
    std::map<std::string, double> out;
    if (r.channel != Channel::kScans) return out;
    const ScanObservations& obs = s.Observations();
    const ScanPrediction& p = s.FullPrediction(model.geometry);
    const auto beams = static_cast<std::size_t>(obs.beams);
    std::vector<std::array<double, 4>> x;
    std::vector<double> y;
    for (std::size_t j = 0; j < p.scans.size(); ++j) {
        const double t = obs.t[p.scans[j]];
        if (t < r.t0 || t > r.t1) continue;
        const Pose a = s.Geometry().CarriageAt(p.scans[j], 0.0);
        const Pose b = s.Geometry().CarriageAt(
            std::min(p.scans[j] + 1, static_cast<std::uint32_t>(p.scans.size() - 1)), 0.0);
        const double dt = j + 1 < p.scans.size() ? obs.t[p.scans[j + 1]] - t : 1.0;
        const double speed = (b.Translation() - a.Translation()).norm() / std::max(dt, 1e-6);
        for (std::size_t bb = static_cast<std::size_t>(*r.beam0);
             bb <= static_cast<std::size_t>(*r.beam1); ++bb) {
            const float e = residual_m[j * beams + bb];
            if (!std::isfinite(e)) continue;
            x.push_back({p.true_m[j * beams + bb], obs.beam_angle_deg[bb], speed, t});
            y.push_back(e);
        }
    }
    const char* names[] = {"range", "beam_angle", "speed", "time"};
    for (int k = 0; k < 4; ++k) {
        double mx = 0, my = 0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            mx += x[i][k];
            my += y[i];
        }
        if (y.size() < 3) break;
        mx /= static_cast<double>(y.size());
        my /= static_cast<double>(y.size());
        double sxy = 0, sxx = 0, syy = 0;
        for (std::size_t i = 0; i < y.size(); ++i) {
            sxy += (x[i][k] - mx) * (y[i] - my);
            sxx += (x[i][k] - mx) * (x[i][k] - mx);
            syy += (y[i] - my) * (y[i] - my);
        }
        out[names[k]] = sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : 0.0;
    }
    return out;
}

}  // namespace sistr::diagnose
