#include "effect_fits.hpp"

#include <chrono>
#include <future>
#include <type_traits>

#include "effect_fit_parts.hpp"

namespace sistr::diagnose {

namespace {

// `fit()` (a Candidate, an optional one or a vector of them) appended to `out`, with its time.
template <class Fit>
void AddTimed(std::vector<Candidate>& out, Fit&& fit) {
    const auto start = std::chrono::steady_clock::now();
    auto found = fit();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    auto add = [&](Candidate c) {
        c.seconds = seconds;
        out.push_back(std::move(c));
    };
    if constexpr (std::is_same_v<decltype(found), Candidate>) {
        add(std::move(found));
    } else if constexpr (std::is_same_v<decltype(found), std::optional<Candidate>>) {
        if (found) add(std::move(*found));
    } else {
        for (Candidate& c : found) add(std::move(c));
    }
}

}  // namespace

std::vector<Candidate> FitCandidates(DiagnoseState& s, const FullModel& cur,
                                     const TakenEffects& taken,
                                     const std::vector<ScanRegionStats>& regions) {
    std::vector<Candidate> out;
    // The geometry effects re-cast the scans at every evaluation: they run on a thread of their
    // own while the range, smoke and gantry effects are fitted on this one (the machine's 2 cores).
    std::future<std::vector<Candidate>> geometric;
    if (s.HasScans()) {
        geometric = std::async(std::launch::async, [&s, &cur, &taken] {
            std::vector<Candidate> found;
            const double geo_base = GeometryNll(s, cur, cur.geometry);
            if (!IsTaken(taken, Effect::kPoseLatency))
                AddTimed(found, [&] { return FitLatency(s, cur, geo_base); });
            if (!IsTaken(taken, Effect::kMountMisalignment))
                AddTimed(found, [&] { return FitMisalignment(s, cur, geo_base); });
            if (!IsTaken(taken, Effect::kMixedPixels))
                AddTimed(found, [&] { return FitMixedPixels(s, cur, geo_base); });
            return found;
        });
        const ScanPrediction fit = s.Predict(cur.geometry, s.FitScans());
        const double base = ScanNll(s, fit, cur.range);
        if (!IsTaken(taken, Effect::kRangeBias))
            AddTimed(out, [&] { return FitBias(s, fit, cur, base); });
        if (!IsTaken(taken, Effect::kRangeScale))
            AddTimed(out, [&] { return FitScaleEffect(s, fit, cur, base); });
        if (!IsTaken(taken, Effect::kWarmupDrift))
            AddTimed(out, [&] { return FitDrift(s, fit, cur, base); });
        if (!IsTaken(taken, Effect::kNoiseLevel))
            AddTimed(out, [&] { return FitNoise(s, fit, cur, base); });
        if (!IsTaken(taken, Effect::kObscurant)) {
            AddTimed(out, [&] { return FitObscurant(s, cur, regions); });
        } else if (!IsTaken(taken, Effect::kDownwashClearing)) {
            AddTimed(out, [&] { return FitDownwash(s, cur); });
        }
    }
    for (int axis = 0; axis < kAxisCount; ++axis) {
        AddTimed(out, [&] { return FitAxis(s, cur, axis, taken); });
    }
    if (geometric.valid()) {
        for (Candidate& c : geometric.get()) out.push_back(std::move(c));
    }
    return out;
}

std::optional<Candidate> RefitEffect(DiagnoseState& s, const FullModel& cur, Effect effect) {
    if (std::optional<Candidate> c = RefitRangeEffect(s, cur, effect)) return c;
    return RefitGeometryEffect(s, cur, effect);
}

FullModel WithoutEffect(const DiagnoseState& s, const FullModel& cur, Effect effect) {
    FullModel m = cur;
    switch (effect) {
        case Effect::kRangeBias:
            m.range.bias_m = s.Nominal().range_bias_m;
            break;
        case Effect::kRangeScale:
            m.range.scale = 0.0;
            break;
        case Effect::kWarmupDrift:
            m.range.drift_amplitude_m = 0.0;
            break;
        case Effect::kNoiseLevel:
            m.range.sd_m = s.Nominal().range_sd_m;
            break;
        case Effect::kPoseLatency:
            m.geometry.latency_s = 0.0;
            break;
        case Effect::kMountMisalignment:
            m.geometry.roll = m.geometry.pitch = m.geometry.yaw = 0.0;
            break;
        default:
            break;  // not one RefitEffect takes
    }
    return m;
}

}  // namespace sistr::diagnose
