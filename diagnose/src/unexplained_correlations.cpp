// What an unexplained region's residuals go with: Pearson correlations with the range, the beam's
// angle, the carriage's speed and the time.
#include "unexplained_correlations.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "sistr/core/statistics.hpp"

namespace sistr::diagnose {

std::map<std::string, double> Correlations(DiagnoseState& s, const FullModel& model,
                                           const std::vector<float>& residual_m,
                                           const DiagnosisRegion& r) {
    std::map<std::string, double> out;
    if (r.channel != Channel::kScans) return out;
    const ScanObservations& obs = s.Observations();
    const ScanPrediction& p = s.FullPrediction(model.geometry);
    const auto beams = static_cast<std::size_t>(obs.beams);
    std::array<std::vector<double>, 4> x;  // range, beam angle, speed, time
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
            x[0].push_back(p.true_m[j * beams + bb]);
            x[1].push_back(obs.beam_angle_deg[bb]);
            x[2].push_back(speed);
            x[3].push_back(t);
            y.push_back(e);
        }
    }
    if (y.size() < 3) return out;
    const char* names[] = {"range", "beam_angle", "speed", "time"};
    for (int k = 0; k < 4; ++k) out[names[k]] = PearsonCorrelation(x[k], y);
    return out;
}

}  // namespace sistr::diagnose
