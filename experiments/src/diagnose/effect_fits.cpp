#include "effect_fits.hpp"

#include <future>

#include "effect_fit_parts.hpp"

namespace sistr::experiments::diagnose {

std::vector<Candidate> FitCandidates(DiagnoseState& s, const FullModel& cur, const std::set<std::string>& taken,
                                     const std::vector<ScanRegionStats>& regions) {
    std::vector<Candidate> out;
    // The geometry effects re-cast the scans at every evaluation: they run on a thread of their
    // own while the range, smoke and gantry effects are fitted on this one (the machine's 2 cores).
    std::future<std::vector<Candidate>> geometric;
    if (s.HasScans()) {
        geometric = std::async(std::launch::async, [&s, &cur, &taken] {
            std::vector<Candidate> found;
            const double geo_base = GeometryNll(s, cur, cur.geometry);
            if (!taken.count("pose_latency")) found.push_back(FitLatency(s, cur, geo_base));
            if (!taken.count("mount_misalignment")) found.push_back(FitMisalignment(s, cur, geo_base));
            if (!taken.count("mixed_pixels")) found.push_back(FitMixedPixels(s, cur, geo_base));
            return found;
        });
        const ScanPrediction fit = s.Predict(cur.geometry, s.FitScans());
        const double base = ScanNll(s, fit, cur.range);
        if (!taken.count("range_bias")) out.push_back(FitBias(s, fit, cur, base));
        if (!taken.count("range_scale")) out.push_back(FitScaleEffect(s, fit, cur, base));
        if (!taken.count("warmup_drift")) out.push_back(FitDrift(s, fit, cur, base));
        if (!taken.count("noise_level")) out.push_back(FitNoise(s, fit, cur, base));
        if (!taken.count("obscurant")) {
            if (auto c = FitObscurant(s, cur, regions)) out.push_back(*c);
        } else if (!taken.count("downwash_clearing")) {
            if (auto c = FitDownwash(s, cur)) out.push_back(*c);
        }
    }
    for (int axis = 0; axis < kAxisCount; ++axis) {
        for (Candidate& c : FitAxis(s, cur, axis, taken)) out.push_back(std::move(c));
    }
    if (geometric.valid()) {
        for (Candidate& c : geometric.get()) out.push_back(std::move(c));
    }
    return out;
}

}  // namespace sistr::experiments::diagnose
