// Part of the effect fits (effect_fits.hpp): the obscurant and the downwash clearing, on the scans
// around the located region.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "continuous_fit.hpp"
#include "effect_fit_parts.hpp"
#include "smoke_table.hpp"

namespace sistr::diagnose {

namespace {

// The largest region whose readings are short or lost often enough to be smoke
// (diagnose.search.smoke_min_fraction).
const ScanRegionStats* SmokeRegion(const std::vector<ScanRegionStats>& regions,
                                   double min_fraction) {
    const ScanRegionStats* best = nullptr;
    for (const ScanRegionStats& r : regions) {
        if (r.short_fraction + r.lost_fraction < min_fraction) continue;
        if (best == nullptr || r.area * (r.short_fraction + r.lost_fraction) >
                                   best->area * (best->short_fraction + best->lost_fraction)) {
            best = &r;
        }
    }
    return best;
}

// The visibility by maximum likelihood from how the target's echo survives (Beer-Lambert), or,
// where the smoke leaves no echo to measure that by, from where this physics puts the volume
// return. `near_current`: r's visibility is a fit on nearly the same smoke; look within a
// factor 1.65 of it first (a quarter of the evaluations), and over the whole range when the optimum
// is not there. The golden-section searches stop with log(V) to within 1e-3 (V to 0.1 %), a small
// fraction of any standard error of V the catalogue's smoke yields (several per cent).
void FitVisibility(const DiagnoseState& s, const ScanPrediction& p, RangeModel& r, double* stderr_v,
                   bool near_current = false) {
    auto nll_v = [&](double log_v) {
        RangeModel q = r;
        q.visibility_m = std::exp(log_v);
        return ScanNll(s, p, q);
    };
    double lv = NAN;
    if (near_current) {
        const double lo = std::log(r.visibility_m) - 0.5, hi = std::log(r.visibility_m) + 0.5;
        lv = MinimiseOnInterval(nll_v, lo, hi, 15);      // 0.618^15 of 1.0
        if (lv - lo < 0.05 || hi - lv < 0.05) lv = NAN;  // at the bracket's end: not inside it
    }
    if (!std::isfinite(lv)) {
        double best = std::log(15.0), best_nll = std::numeric_limits<double>::infinity();
        for (double g = std::log(SmokeTable::kMinVisibility);
             g <= std::log(SmokeTable::kMaxVisibility); g += 0.25) {
            const double v = nll_v(g);
            if (v < best_nll) {
                best_nll = v;
                best = g;
            }
        }
        lv = MinimiseOnInterval(nll_v, best - 0.25, best + 0.25, 14);  // 0.618^14 of 0.5
    }
    r.visibility_m = std::exp(lv);
    if (stderr_v) {
        const double h = 0.05, v0 = nll_v(lv);
        const double curvature = (nll_v(lv - h) - 2 * v0 + nll_v(lv + h)) / (h * h);
        *stderr_v = curvature > 0 ? r.visibility_m / std::sqrt(curvature) : NAN;
    }
    if (r.visibility_m < 1.5 * SmokeTable::kMinVisibility) {  // saturated: no echo survives
        r.visibility_m = SmokeTable::Get().VisibilityForSmokeReturn(r.smoke_mean_m);
        if (stderr_v) *stderr_v = NAN;
    }
}

// Of the beams in the smoke that lose their target: the share that return from the volume.
void FitSmokeReturns(const DiagnoseState& s, const ScanPrediction& p, RangeModel& r) {
    const auto max_range_m = s.Observations().max_range_m;
    const double short_sigmas = s.Nominal().locate.short_sigmas;
    std::vector<double> shorts;
    std::size_t lost = 0;
    ForEachSmokeReading(s, p, r, [&](float m, float tr) {
        if (m == 0.0f) {
            if (std::isfinite(tr) && tr < max_range_m) ++lost;
        } else if (!std::isfinite(tr) || m < tr - short_sigmas * r.sd_m) {
            shorts.push_back(m);
        }
    });
    if (shorts.size() > 10) {
        r.smoke_mean_m = Median(shorts);
        for (double& v : shorts) v = std::abs(v - r.smoke_mean_m);
        r.smoke_sd_m = std::clamp(1.4826 * Median(shorts), 0.005, 1.0);
    }
    const double total = static_cast<double>(shorts.size() + lost);
    if (total > 0)
        r.smoke_return_share = std::clamp(static_cast<double>(shorts.size()) / total, 0.001, 0.999);
}

// The NLL of `p` for any placement of the smoke (its time span and beams, less a cleared sector)
// with the smoke's physics held: every sample scores either as in the smoke or as in clear air,
// so two passes and prefix sums over (scan, beam) give each placement exactly, where the edge and
// sector searches had made a pass over the region for every one of a few hundred placements.
class SmokePlacements {
  public:
    SmokePlacements(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& physics)
        : obs_(s.Observations()), beams_(static_cast<std::size_t>(obs_.beams)) {
        RangeModel everywhere = physics;
        everywhere.obscurant = true;
        everywhere.t0 = -std::numeric_limits<double>::infinity();
        everywhere.t1 = std::numeric_limits<double>::infinity();
        everywhere.beam0 = 0;
        everywhere.beam1 = obs_.beams - 1;
        everywhere.clear_half_angle_deg = -1.0;
        RangeModel nowhere = physics;
        nowhere.obscurant = false;
        std::vector<float> in, out;
        ScoreScans(obs_, p, everywhere, &in);
        ScoreScans(obs_, p, nowhere, &out);
        const std::size_t w = beams_ + 1;
        prefix_.assign((p.scans.size() + 1) * w, 0.0);
        for (std::size_t j = 0; j < p.scans.size(); ++j) {
            times_.push_back(obs_.t[p.scans[j]]);
            double row = 0.0;
            for (std::size_t b = 0; b < beams_; ++b) {
                const std::size_t k = j * beams_ + b;
                clear_ += out[k];
                row += static_cast<double>(in[k]) - static_cast<double>(out[k]);
                prefix_[(j + 1) * w + b + 1] = prefix_[j * w + b + 1] + row;
            }
        }
    }

    double Nll(const RangeModel& placement) const {
        if (!placement.obscurant) return clear_;
        // Scans in [t0, t1] (in time order), beams in [beam0, beam1].
        const auto j0 = static_cast<std::size_t>(
            std::lower_bound(times_.begin(), times_.end(), placement.t0) - times_.begin());
        const auto j1 = static_cast<std::size_t>(
            std::upper_bound(times_.begin(), times_.end(), placement.t1) - times_.begin());
        const int b0 = std::max(placement.beam0, 0), b1 = std::min(placement.beam1, obs_.beams - 1);
        double nll = clear_ + Rect(j0, j1, b0, b1);
        if (placement.clear_half_angle_deg >= 0.0) {
            int c0 = obs_.beams, c1 = -1;
            for (int b = 0; b < obs_.beams; ++b) {
                if (std::abs(obs_.beam_angle_deg[static_cast<std::size_t>(b)] - 90.0) <=
                    placement.clear_half_angle_deg) {
                    c0 = std::min(c0, b);
                    c1 = b;
                }
            }
            nll -= Rect(j0, j1, std::max(b0, c0), std::min(b1, c1));
        }
        return nll;
    }

  private:
    // The sum of (in smoke - clear) over scans [j0, j1) and beams [b0, b1].
    double Rect(std::size_t j0, std::size_t j1, int b0, int b1) const {
        if (j1 <= j0 || b1 < b0) return 0.0;
        const std::size_t w = beams_ + 1, lo = static_cast<std::size_t>(b0),
                          hi = static_cast<std::size_t>(b1) + 1;
        return prefix_[j1 * w + hi] - prefix_[j0 * w + hi] - prefix_[j1 * w + lo] +
               prefix_[j0 * w + lo];
    }

    const ScanObservations& obs_;
    std::size_t beams_;
    double clear_ = 0.0;
    std::vector<double> times_;
    std::vector<double> prefix_;  // (scans + 1) x (beams + 1)
};

}  // namespace

std::optional<Candidate> FitObscurant(DiagnoseState& s, const FullModel& cur,
                                      const std::vector<ScanRegionStats>& regions) {
    const NominalModel::Search& search = s.Nominal().search;
    const ScanRegionStats* found = SmokeRegion(regions, search.smoke_min_fraction);
    if (found == nullptr) return std::nullopt;
    // Smoke cleared in the middle (downwash) splits into regions side by side: join those that
    // share its time.
    ScanRegionStats joined = *found;
    ScanRegionStats* region = &joined;
    for (const ScanRegionStats& other : regions) {
        if (other.short_fraction + other.lost_fraction < search.smoke_min_fraction) continue;
        if (std::min(other.region.t1, joined.region.t1) -
                std::max(other.region.t0, joined.region.t0) <=
            0)
            continue;
        joined.region.t0 = std::min(joined.region.t0, other.region.t0);
        joined.region.t1 = std::max(joined.region.t1, other.region.t1);
        joined.region.beam0 = std::min(*joined.region.beam0, *other.region.beam0);
        joined.region.beam1 = std::max(*joined.region.beam1, *other.region.beam1);
    }
    const double margin = search.smoke_margin_s;
    const ScanPrediction p = s.Predict(
        cur.geometry, s.ScansBetween(region->region.t0 - margin, region->region.t1 + margin));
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
    const double scan_dt = (obs.t.back() - obs.t.front()) /
                           static_cast<double>(std::max<std::size_t>(1, obs.t.size() - 1));
    for (int pass = 0; pass < 2; ++pass) {
        const SmokePlacements placements(s, p, r);
        for (int edge = 0; edge < 4; ++edge) {
            for (double step : {16.0, 8.0, 4.0, 2.0, 1.0}) {
                for (bool improved = true; improved;) {
                    improved = false;
                    const double now = placements.Nll(r);
                    for (double sign : {-1.0, 1.0}) {
                        RangeModel q = r;
                        if (edge == 0) q.t0 += sign * step * scan_dt;
                        if (edge == 1) q.t1 += sign * step * scan_dt;
                        if (edge == 2)
                            q.beam0 = std::max(0, q.beam0 + static_cast<int>(sign * step));
                        if (edge == 3)
                            q.beam1 =
                                std::min(obs.beams - 1, q.beam1 + static_cast<int>(sign * step));
                        if (q.t1 <= q.t0 || q.beam1 < q.beam0) continue;
                        if (placements.Nll(q) < now - 1e-6) {
                            r = q;
                            improved = true;
                            break;
                        }
                    }
                }
            }
        }
        FitSmokeReturns(s, p, r);
        FitVisibility(s, p, r, nullptr, true);
    }
    double stderr_v = NAN;
    FitVisibility(s, p, r, &stderr_v, true);
    const double v0 = ScanNll(s, p, r);
    FullModel m = cur;
    m.range = r;
    Candidate c =
        Make(ObscurantParams{r.visibility_m, r.t0, r.t1, r.beam0, r.beam1}, m, v0 - base, 5);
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
    const SmokePlacements placements(s, p, cur.range);
    double best = -1.0, best_nll = placements.Nll(cur.range);
    for (double h = 0.0; h <= 90.0; h += res) {
        RangeModel q = cur.range;
        q.clear_half_angle_deg = h;
        const double v = placements.Nll(q);
        if (v < best_nll) {
            best_nll = v;
            best = h;
        }
    }
    if (best < 0) return std::nullopt;
    FullModel m = cur;
    m.range.clear_half_angle_deg = best;
    // The cleared sector no longer counts as smoke that let the echo through: the visibility again.
    const ScanPrediction region =
        s.Predict(cur.geometry, s.ScansBetween(cur.range.t0 - s.Nominal().search.smoke_margin_s,
                                               cur.range.t1 + s.Nominal().search.smoke_margin_s));
    FitSmokeReturns(s, region, m.range);
    FitVisibility(s, region, m.range, nullptr, true);
    best_nll = ScanNll(s, p, m.range);
    Candidate c = Make(DownwashClearingParams{best}, m, best_nll - base, 1);
    c.stderr_["half_angle_deg"] =
        res / std::sqrt(12.0);  // a discrete search: the grid's resolution
    return c;
}

}  // namespace sistr::diagnose
