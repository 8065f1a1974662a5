// Part of the effect fits (effect_fits.hpp): the geometry effects (latency, mount, mixed pixels);
// each evaluation casts again.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "continuous_fit.hpp"
#include "effect_fit_parts.hpp"
#include "printf_text.hpp"

namespace sistr::diagnose {
namespace {

// Geometry fits re-cast every evaluation: on every other scan of the fit subset.
std::vector<std::uint32_t> GeometryScans(const DiagnoseState& s) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < s.FitScans().size(); i += 2) out.push_back(s.FitScans()[i]);
    return out;
}

double GeoScale(const DiagnoseState& s) {
    return static_cast<double>(s.AllScans().size()) / static_cast<double>(GeometryScans(s).size());
}

}  // namespace

double GeometryNll(const DiagnoseState& s, const FullModel& cur, const GeometryParams& g) {
    static thread_local std::vector<std::uint32_t> scans;
    scans = GeometryScans(s);
    return ScanNll(s, s.Predict(g, scans), cur.range);
}

namespace {

// Ceres on the latency from `start` (a grid's best, or the value kept so far).
Candidate LatencyFrom(const DiagnoseState& s, const FullModel& cur, double base, double start) {
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            GeometryParams g = cur.geometry;
            g.latency_s = x[0];
            return GeometryNll(s, cur, g);
        },
        {start}, {0.005}, GeoScale(s));
    FullModel m = cur;
    m.geometry.latency_s = fit.x[0];
    Candidate c = Make(PoseLatencyParams{fit.x[0]}, m, (fit.nll - base) * GeoScale(s), 1);
    c.stderr_["latency_s"] = fit.stderr_[0];
    return c;
}

// Ceres on roll, pitch and yaw together from `start`.
Candidate MountFrom(const DiagnoseState& s, const FullModel& cur, double base,
                    const std::vector<double>& start) {
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            GeometryParams g = cur.geometry;
            g.roll = x[0];
            g.pitch = x[1];
            g.yaw = x[2];
            return GeometryNll(s, cur, g);
        },
        start, {0.002, 0.002, 0.002}, GeoScale(s));
    FullModel m = cur;
    m.geometry.roll = fit.x[0];
    m.geometry.pitch = fit.x[1];
    m.geometry.yaw = fit.x[2];
    Candidate c = Make(MountMisalignmentParams{fit.x[0], fit.x[1], fit.x[2]}, m,
                       (fit.nll - base) * GeoScale(s), 3);
    const char* keys[] = {"roll", "pitch", "yaw"};
    for (std::size_t i = 0; i < 3; ++i) c.stderr_[keys[i]] = fit.stderr_[i];
    return c;
}

}  // namespace

Candidate FitLatency(const DiagnoseState& s, const FullModel& cur, double base) {
    double best = cur.geometry.latency_s, best_nll = std::numeric_limits<double>::infinity();
    // A starting grid 20 ms apart over the search range (diagnose.search.latency_s), ends included.
    const double range = s.Nominal().search.latency_s;
    for (double l = -range; l <= range + 1e-4; l += 0.02) {
        GeometryParams g = cur.geometry;
        g.latency_s = cur.geometry.latency_s + l;
        const double v = GeometryNll(s, cur, g);
        if (v < best_nll) {
            best_nll = v;
            best = g.latency_s;
        }
    }
    return LatencyFrom(s, cur, base, best);
}

Candidate FitMisalignment(const DiagnoseState& s, const FullModel& cur, double base) {
    // A coarse start per angle (the likelihood is flat far from the answer), then all three.
    std::vector<double> x0{cur.geometry.roll, cur.geometry.pitch, cur.geometry.yaw};
    const double range = s.Nominal().search.misalignment_rad;
    for (int axis = 0; axis < 3; ++axis) {
        double best = x0[axis], best_nll = std::numeric_limits<double>::infinity();
        for (double d = -range; d <= range + 1e-4; d += 0.02) {
            GeometryParams g = cur.geometry;
            double* angle = axis == 0 ? &g.roll : axis == 1 ? &g.pitch : &g.yaw;
            *angle = x0[axis] + d;
            const double v = GeometryNll(s, cur, g);
            if (v < best_nll) {
                best_nll = v;
                best = *angle;
            }
        }
        x0[axis] = best;
    }
    return MountFrom(s, cur, base, x0);
}

namespace {

// A footprint straddling a depth edge reads between its surfaces; a thin beam reads one or the
// other. The footprint's wider likelihood at edges also soaks up misfit that has nothing to do
// with a footprint (a mount a little off moves every edge), so mixed pixels are named only when
// there are depth edges under the beams (a range step of diagnose.identify.edge_step_m to a
// neighbouring beams' ranges, all three within reach: a slope is no edge) and the readings of the
// beams straddling them do lie between the surfaces: in a quarter of them at least (a real
// footprint: more than half), and far more often than the outliers would. Readings put down to
// smoke are no footprint's: smoke's short returns also lie between the surfaces.
std::string BetweenTheSurfacesVeto(const DiagnoseState& s, const FullModel& cur,
                                   const GeometryParams& g) {
    const NominalModel::MixedPixels& t = s.Nominal().mixed_pixels;
    const NominalModel::Identify& id = s.Nominal().identify;
    const ScanPrediction p = s.Predict(g, s.FitScans());
    const ScanObservations& obs = s.Observations();
    const auto beams = static_cast<std::size_t>(obs.beams);
    const double margin = t.between_margin_sd * cur.range.sd_m;
    // NaN beyond the reach: a floor running out of range is no depth edge.
    auto range = [&](std::size_t scan, std::size_t b) {
        const float r = p.true_m[scan * beams + b];
        return std::isfinite(r) && r < obs.max_range_m ? static_cast<double>(r) : NAN;
    };
    double between = 0.0, by_chance = 0.0, at_edges = 0.0;
    for (const MixedPixelSpread& x : p.mixed) {
        const std::size_t scan = x.sample / beams, b = x.sample % beams;
        if (cur.range.InSmoke(obs.t[p.scans[scan]], static_cast<int>(b), obs.beam_angle_deg[b]))
            continue;
        const bool edge =
            b > 0 && b + 1 < beams &&
            std::abs(range(scan, b - 1) - 2 * range(scan, b) + range(scan, b + 1)) > id.edge_step_m;
        if (!edge) continue;
        at_edges += 1.0;
        const double lo = x.near_m + margin, hi = x.far_m - margin;
        if (hi <= lo) continue;
        const float r = obs.measured_m[p.scans[scan] * beams + b];
        if (r > lo && r < hi) ++between;
        by_chance += cur.range.outlier_fraction * (hi - lo) / obs.max_range_m;
    }
    if (at_edges < id.mixed_min_edge_beams) {
        return PrintfText(
            "no depth edges under the beams show it: %.0f of the fit subset's beams straddle "
            "one (needs %d)",
            at_edges, id.mixed_min_edge_beams);
    }
    if (between >= t.min_between_share * at_edges &&
        between > t.chance_factor * by_chance + t.chance_extra)
        return {};
    return PrintfText("only %.0f of %.0f beams straddling a depth edge read between its surfaces",
                      between, at_edges);
}

}  // namespace

Candidate FitMixedPixels(const DiagnoseState& s, const FullModel& cur, double base) {
    double best = 0.0, best_nll = std::numeric_limits<double>::infinity();
    // A starting grid for the golden-section refinement around its best; the smallest footprint
    // named is diagnose.min_effect.divergence_rad.
    for (double d : {0.003, 0.006, 0.01, 0.015, 0.02, 0.025, 0.03, 0.04, 0.05, 0.065}) {
        GeometryParams g = cur.geometry;
        g.divergence_rad = d;
        const double v = GeometryNll(s, cur, g);
        if (v < best_nll) {
            best_nll = v;
            best = d;
        }
    }
    auto nll_at = [&](double d) {
        GeometryParams g = cur.geometry;
        g.divergence_rad = d;
        return GeometryNll(s, cur, g);
    };
    const double refined = MinimiseOnInterval(nll_at, best * 0.7, best * 1.3, 12);
    const double v = nll_at(refined);
    // The footprint sampling makes the likelihood step-like: the error from the curvature of a
    // parabola through three points a tenth apart.
    const double h = 0.1 * refined, lo = nll_at(refined - h), hi = nll_at(refined + h);
    const double curvature = (lo - 2 * v + hi) / (h * h) * GeoScale(s);
    FullModel m = cur;
    m.geometry.divergence_rad = refined;
    Candidate c = Make(MixedPixelsParams{refined}, m, (v - base) * GeoScale(s), 1);
    c.stderr_["beam_divergence_rad"] = curvature > 0 ? 1.0 / std::sqrt(curvature) : NAN;
    c.veto = BetweenTheSurfacesVeto(s, cur, m.geometry);
    return c;
}

std::optional<Candidate> RefitGeometryEffect(const DiagnoseState& s, const FullModel& cur,
                                             Effect effect) {
    if (effect != Effect::kPoseLatency && effect != Effect::kMountMisalignment) return std::nullopt;
    const double base = GeometryNll(s, cur, cur.geometry);
    if (effect == Effect::kPoseLatency) return LatencyFrom(s, cur, base, cur.geometry.latency_s);
    return MountFrom(s, cur, base, {cur.geometry.roll, cur.geometry.pitch, cur.geometry.yaw});
}

}  // namespace sistr::diagnose
