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

std::optional<Candidate> RefitEffect(DiagnoseState& s, const FullModel& cur, const std::string& name) {
    if (std::optional<Candidate> c = RefitRangeEffect(s, cur, name)) return c;
    return RefitGeometryEffect(s, cur, name);
}

FullModel WithoutEffect(const DiagnoseState& s, const FullModel& cur, const std::string& name) {
    FullModel m = cur;
    if (name == "range_bias") m.range.bias_m = s.Nominal().range_bias_m;
    if (name == "range_scale") m.range.scale = 0.0;
    if (name == "warmup_drift") m.range.drift_amplitude_m = 0.0;
    if (name == "noise_level") m.range.sd_m = s.Nominal().range_sd_m;
    if (name == "pose_latency") m.geometry.latency_s = 0.0;
    if (name == "mount_misalignment") m.geometry.roll = m.geometry.pitch = m.geometry.yaw = 0.0;
    return m;
}

}  // namespace sistr::experiments::diagnose
