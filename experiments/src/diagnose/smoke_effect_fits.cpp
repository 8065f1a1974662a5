// Part of the effect fits (effect_fits.hpp): the obscurant and the downwash clearing, on the scans around the located region.
#include <algorithm>
#include <cmath>
#include <limits>

#include "continuous_fit.hpp"
#include "effect_fit_parts.hpp"
#include "smoke_table.hpp"

namespace sistr::experiments::diagnose {


namespace {

const ScanRegionStats* SmokeRegion(const std::vector<ScanRegionStats>& regions) {
    const ScanRegionStats* best = nullptr;
    for (const ScanRegionStats& r : regions) {
        if (r.short_fraction + r.lost_fraction < 0.15) continue;
        if (best == nullptr || r.area * (r.short_fraction + r.lost_fraction) >
                                   best->area * (best->short_fraction + best->lost_fraction)) {
            best = &r;
        }
    }
    return best;
}

// The visibility by maximum likelihood from how the target's echo survives (Beer-Lambert), or,
// where the smoke leaves no echo to measure that by, from where this physics puts the volume return.
void FitVisibility(const DiagnoseState& s, const ScanPrediction& p, RangeModel& r, double* stderr_v) {
    auto nll_v = [&](double log_v) {
        RangeModel q = r;
        q.visibility_m = std::exp(log_v);
        return ScanNll(s, p, q);
    };
    double best = std::log(15.0), best_nll = std::numeric_limits<double>::infinity();
    for (double lv = std::log(SmokeTable::kMinVisibility); lv <= std::log(SmokeTable::kMaxVisibility); lv += 0.25) {
        const double v = nll_v(lv);
        if (v < best_nll) {
            best_nll = v;
            best = lv;
        }
    }
    const double lv = MinimiseOnInterval(nll_v, best - 0.25, best + 0.25, 25);
    r.visibility_m = std::exp(lv);
    const double h = 0.05, v0 = nll_v(lv);
    const double curvature = (nll_v(lv - h) - 2 * v0 + nll_v(lv + h)) / (h * h);
    if (stderr_v) *stderr_v = curvature > 0 ? r.visibility_m / std::sqrt(curvature) : NAN;
    if (r.visibility_m < 1.5 * SmokeTable::kMinVisibility) {  // saturated: no echo survives
        r.visibility_m = SmokeTable::Get().VisibilityForSmokeReturn(r.smoke_mean_m);
        if (stderr_v) *stderr_v = NAN;
    }
}

// Of the beams in the smoke that lose their target: the share that return from the volume.
void FitSmokeReturns(const DiagnoseState& s, const ScanPrediction& p, RangeModel& r) {
    const ScanObservations& obs = s.Observations();
    const auto beams = static_cast<std::size_t>(obs.beams);
    std::vector<double> shorts;
    std::size_t lost = 0;
    for (std::size_t j = 0; j < p.scans.size(); ++j) {
        const double t = obs.t[p.scans[j]];
        for (std::size_t b = 0; b < beams; ++b) {
            if (!r.InSmoke(t, static_cast<int>(b), obs.beam_angle_deg[b])) continue;
            const float m = obs.measured_m[p.scans[j] * beams + b];
            const float tr = p.true_m[j * beams + b];
            if (m == 0.0f) {
                if (std::isfinite(tr) && tr < obs.max_range_m) ++lost;
            } else if (!std::isfinite(tr) || m < tr - 5 * r.sd_m) {
                shorts.push_back(m);
            }
        }
    }
    if (shorts.size() > 10) {
        r.smoke_mean_m = Median(shorts);
        for (double& v : shorts) v = std::abs(v - r.smoke_mean_m);
        r.smoke_sd_m = std::clamp(1.4826 * Median(shorts), 0.005, 1.0);
    }
    const double total = static_cast<double>(shorts.size() + lost);
    if (total > 0) r.smoke_return_share = std::clamp(static_cast<double>(shorts.size()) / total, 0.001, 0.999);
}

}  // namespace

std::optional<Candidate> FitObscurant(DiagnoseState& s, const FullModel& cur, const std::vector<ScanRegionStats>& regions) {
    const ScanRegionStats* found = SmokeRegion(regions);
    if (found == nullptr) return std::nullopt;
    // Smoke cleared in the middle (downwash) splits into regions side by side: join those that
    // share its time.
    ScanRegionStats joined = *found;
    ScanRegionStats* region = &joined;
    for (const ScanRegionStats& other : regions) {
        if (other.short_fraction + other.lost_fraction < 0.15) continue;
        if (std::min(other.region.t1, joined.region.t1) - std::max(other.region.t0, joined.region.t0) <= 0) continue;
        joined.region.t0 = std::min(joined.region.t0, other.region.t0);
        joined.region.t1 = std::max(joined.region.t1, other.region.t1);
        joined.region.beam0 = std::min(*joined.region.beam0, *other.region.beam0);
        joined.region.beam1 = std::max(*joined.region.beam1, *other.region.beam1);
    }
    const double margin = 3.0;
    const ScanPrediction p = s.Predict(cur.geometry, s.ScansBetween(region->region.t0 - margin, region->region.t1 + margin));
    if (p.scans.empty()) return std::nullopt;
    const double base = ScanNll(s, p, cur.range);
    RangeModel r = cur.range;
    r.obscurant = true;
    r.t0 = region->region.t0;
    r.t1 = region->region.t1;
    r.beam0 = *region->region.beam0;
    r.beam1 = *region->region.beam1;
    r.smoke_mean_m = region->median_short_m > 0 ? region->median_short_m : 1.0;
    r.smoke_sd_m = std::clamp(region->mad_short_m, 0.01, 1.0);
    FitSmokeReturns(s, p, r);
    FitVisibility(s, p, r, nullptr);
    // Where the smoke starts and ends, in time and beams: move each edge while it helps.
    const ScanObservations& obs = s.Observations();
    const double scan_dt = (obs.t.back() - obs.t.front()) / static_cast<double>(std::max<std::size_t>(1, obs.t.size() - 1));
    for (int pass = 0; pass < 2; ++pass) {
        for (int edge = 0; edge < 4; ++edge) {
            for (double step : {16.0, 8.0, 4.0, 2.0, 1.0}) {
                for (bool improved = true; improved;) {
                    improved = false;
                    const double now = ScanNll(s, p, r);
                    for (double sign : {-1.0, 1.0}) {
                        RangeModel q = r;
                        if (edge == 0) q.t0 += sign * step * scan_dt;
                        if (edge == 1) q.t1 += sign * step * scan_dt;
                        if (edge == 2) q.beam0 = std::max(0, q.beam0 + static_cast<int>(sign * step));
                        if (edge == 3) q.beam1 = std::min(obs.beams - 1, q.beam1 + static_cast<int>(sign * step));
                        if (q.t1 <= q.t0 || q.beam1 < q.beam0) continue;
                        if (ScanNll(s, p, q) < now - 1e-6) {
                            r = q;
                            improved = true;
                            break;
                        }
                    }
                }
            }
        }
        FitSmokeReturns(s, p, r);
        FitVisibility(s, p, r, nullptr);
    }
    double stderr_v = NAN;
    FitVisibility(s, p, r, &stderr_v);
    const double v0 = ScanNll(s, p, r);
    FullModel m = cur;
    m.range = r;
    Candidate c = Make("obscurant", m, v0 - base, 5);
    c.params = {{"visibility_m", r.visibility_m}, {"t0", r.t0}, {"t1", r.t1}, {"beam0", r.beam0}, {"beam1", r.beam1}};
    c.stderr_["visibility_m"] = stderr_v;
    return c;
}

std::optional<Candidate> FitDownwash(DiagnoseState& s, const FullModel& cur) {
    if (!cur.range.obscurant || cur.range.clear_half_angle_deg >= 0) return std::nullopt;
    const ScanPrediction p = s.Predict(cur.geometry, s.ScansBetween(cur.range.t0, cur.range.t1));
    if (p.scans.empty()) return std::nullopt;
    const double base = ScanNll(s, p, cur.range);
    const ScanObservations& obs = s.Observations();
    const double res = obs.beams > 1 ? obs.beam_angle_deg[1] - obs.beam_angle_deg[0] : 0.5;
    double best = -1.0, best_nll = base;
    for (double h = 0.0; h <= 90.0; h += res) {
        RangeModel q = cur.range;
        q.clear_half_angle_deg = h;
        const double v = ScanNll(s, p, q);
        if (v < best_nll) {
            best_nll = v;
            best = h;
        }
    }
    if (best < 0) return std::nullopt;
    FullModel m = cur;
    m.range.clear_half_angle_deg = best;
    // The cleared sector no longer counts as smoke that let the echo through: the visibility again.
    const ScanPrediction region = s.Predict(cur.geometry, s.ScansBetween(cur.range.t0 - 3.0, cur.range.t1 + 3.0));
    FitSmokeReturns(s, region, m.range);
    FitVisibility(s, region, m.range, nullptr);
    best_nll = ScanNll(s, p, m.range);
    Candidate c = Make("downwash_clearing", m, best_nll - base, 1);
    c.params["half_angle_deg"] = best;
    c.stderr_["half_angle_deg"] = res / std::sqrt(12.0);  // a discrete search: the grid's resolution
    return c;
}

}  // namespace sistr::experiments::diagnose
