#include "effect_fits.hpp"

#include <algorithm>
#include <cmath>
#include <future>
#include <limits>

#include "continuous_fit.hpp"
#include "smoke_table.hpp"

namespace sistr::experiments::diagnose {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

double ScanNll(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& m) {
    return ScoreScans(s.Observations(), p, m).nll;
}

double Median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
}

// Residuals (reading - model mean) and true ranges of readings with a return on both sides
// within 5 sd (robust starting points for the range effects).
void Residuals(const DiagnoseState& s, const ScanPrediction& p, const RangeModel& m, std::vector<double>& e,
               std::vector<double>& truth, std::vector<double>& t) {
    const auto beams = static_cast<std::size_t>(s.Observations().beams);
    for (std::size_t j = 0; j < p.scans.size(); ++j) {
        const double time = s.Observations().t[p.scans[j]];
        for (std::size_t b = 0; b < beams; ++b) {
            const float r = s.Observations().measured_m[p.scans[j] * beams + b];
            const float tr = p.true_m[j * beams + b];
            if (r <= 0.0f || !std::isfinite(tr) || m.InSmoke(time, static_cast<int>(b), s.Observations().beam_angle_deg[b])) continue;
            const double d = r - m.Mean(tr, time);
            if (std::abs(d) > 0.25) continue;
            e.push_back(d);
            truth.push_back(tr);
            t.push_back(time);
        }
    }
}

Candidate Make(std::string name, const FullModel& model, double delta_nll, int parameters) {
    Candidate c;
    c.name = std::move(name);
    c.model = model;
    c.delta_nll = delta_nll;
    c.parameters = parameters;
    return c;
}

// --- range effects, on the fit subset's prediction ---

Candidate FitBias(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur, double base) {
    std::vector<double> e, truth, t;
    Residuals(s, p, cur.range, e, truth, t);
    const double start = cur.range.bias_m + Median(e);
    FullModel m = cur;
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            RangeModel r = cur.range;
            r.bias_m = x[0];
            return ScanNll(s, p, r);
        },
        {start}, {0.002}, s.FitScale());
    m.range.bias_m = fit.x[0];
    Candidate c = Make("range_bias", m, (fit.nll - base) * s.FitScale(), 1);
    c.params["bias_m"] = fit.x[0];
    c.stderr_["bias_m"] = fit.stderr_[0];
    return c;
}

Candidate FitScaleEffect(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur, double base) {
    std::vector<double> e, truth, t, ratio;
    Residuals(s, p, cur.range, e, truth, t);
    for (std::size_t i = 0; i < e.size(); ++i) {
        if (truth[i] > 0.3) ratio.push_back(e[i] / truth[i]);
    }
    const double start = cur.range.scale + Median(ratio);
    FullModel m = cur;
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            RangeModel r = cur.range;
            r.scale = x[0];
            return ScanNll(s, p, r);
        },
        {start}, {0.001}, s.FitScale());
    m.range.scale = fit.x[0];
    Candidate c = Make("range_scale", m, (fit.nll - base) * s.FitScale(), 1);
    c.params["scale"] = fit.x[0];
    c.stderr_["scale"] = fit.stderr_[0];
    return c;
}

Candidate FitDrift(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur, double base) {
    std::vector<double> e, truth, t;
    Residuals(s, p, cur.range, e, truth, t);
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
        for (std::size_t i = 0; i < e.size(); ++i) sse += std::pow(e[i] - amp * std::exp(-t[i] / tau), 2);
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
    Candidate c = Make("warmup_drift", m, (fit.nll - base) * s.FitScale(), 2);
    c.params["amplitude_m"] = fit.x[0];
    c.params["time_constant_s"] = m.range.drift_time_constant_s;
    c.stderr_["amplitude_m"] = fit.stderr_[0];
    c.stderr_["time_constant_s"] = fit.stderr_[1] * m.range.drift_time_constant_s;
    return c;
}

Candidate FitNoise(const DiagnoseState& s, const ScanPrediction& p, const FullModel& cur, double base) {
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
    Candidate c = Make("noise_level", m, (fit.nll - base) * s.FitScale(), 1);
    c.params["sd_m"] = m.range.sd_m;
    c.stderr_["sd_m"] = fit.stderr_[0] * m.range.sd_m;
    return c;
}

// --- geometric effects: each evaluation casts the fit subset again ---

// Geometry fits re-cast every evaluation: on every other scan of the fit subset.
std::vector<std::uint32_t> GeometryScans(const DiagnoseState& s) {
    std::vector<std::uint32_t> out;
    for (std::size_t i = 0; i < s.FitScans().size(); i += 2) out.push_back(s.FitScans()[i]);
    return out;
}

double GeoScale(const DiagnoseState& s) {
    return static_cast<double>(s.AllScans().size()) / static_cast<double>(GeometryScans(s).size());
}

double GeometryNll(const DiagnoseState& s, const FullModel& cur, const GeometryParams& g) {
    static thread_local std::vector<std::uint32_t> scans;
    scans = GeometryScans(s);
    return ScanNll(s, s.Predict(g, scans), cur.range);
}

Candidate FitLatency(const DiagnoseState& s, const FullModel& cur, double base) {
    double best = cur.geometry.latency_s, best_nll = std::numeric_limits<double>::infinity();
    for (double l = -0.3; l <= 0.3001; l += 0.02) {
        GeometryParams g = cur.geometry;
        g.latency_s = cur.geometry.latency_s + l;
        const double v = GeometryNll(s, cur, g);
        if (v < best_nll) {
            best_nll = v;
            best = g.latency_s;
        }
    }
    FullModel m = cur;
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            GeometryParams g = cur.geometry;
            g.latency_s = x[0];
            return GeometryNll(s, cur, g);
        },
        {best}, {0.005}, GeoScale(s));
    m.geometry.latency_s = fit.x[0];
    Candidate c = Make("pose_latency", m, (fit.nll - base) * GeoScale(s), 1);
    c.params["latency_s"] = fit.x[0];
    c.stderr_["latency_s"] = fit.stderr_[0];
    return c;
}

Candidate FitMisalignment(const DiagnoseState& s, const FullModel& cur, double base) {
    // A coarse start per angle (the likelihood is flat far from the answer), then all three.
    std::vector<double> x0{cur.geometry.roll, cur.geometry.pitch, cur.geometry.yaw};
    for (int axis = 0; axis < 3; ++axis) {
        double best = x0[axis], best_nll = std::numeric_limits<double>::infinity();
        for (double d = -0.06; d <= 0.0601; d += 0.02) {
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
    const auto fit = FitContinuous(
        [&](std::span<const double> x) {
            GeometryParams g = cur.geometry;
            g.roll = x[0];
            g.pitch = x[1];
            g.yaw = x[2];
            return GeometryNll(s, cur, g);
        },
        x0, {0.002, 0.002, 0.002}, GeoScale(s));
    FullModel m = cur;
    m.geometry.roll = fit.x[0];
    m.geometry.pitch = fit.x[1];
    m.geometry.yaw = fit.x[2];
    Candidate c = Make("mount_misalignment", m, (fit.nll - base) * GeoScale(s), 3);
    const char* names[] = {"roll", "pitch", "yaw"};
    for (int i = 0; i < 3; ++i) {
        c.params[names[i]] = fit.x[i];
        c.stderr_[names[i]] = fit.stderr_[i];
    }
    return c;
}

Candidate FitMixedPixels(const DiagnoseState& s, const FullModel& cur, double base) {
    double best = 0.0, best_nll = std::numeric_limits<double>::infinity();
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
    Candidate c = Make("mixed_pixels", m, (v - base) * GeoScale(s), 1);
    c.params["beam_divergence_rad"] = refined;
    c.stderr_["beam_divergence_rad"] = curvature > 0 ? 1.0 / std::sqrt(curvature) : NAN;
    return c;
}

// --- the obscurant and the downwash clearing, on the scans around the located region ---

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

// --- gantry effects, per axis ---

double AxisNll(const DiagnoseState& s, int axis, const AxisModel& m) {
    return ScoreAxis(s.Gantry(), axis, m, s.AxisSd(axis)).nll;
}

std::vector<Candidate> FitAxis(const DiagnoseState& s, const FullModel& cur, int axis, const std::set<std::string>& taken) {
    std::vector<Candidate> out;
    const GantrySeries& g = s.Gantry();
    const double vmax_cmd = g.max_commanded_speed[axis];
    if (!(vmax_cmd > 0)) return out;
    const AxisModel now = cur.axes[axis];
    const double base = AxisNll(s, axis, now);
    const std::string an = AxisName(axis);
    if (!taken.count("servo_lag:" + an)) {
        auto nll = [&](double log_tau) {
            AxisModel m = now;
            m.lag_time_constant_s = std::exp(log_tau);
            return AxisNll(s, axis, m);
        };
        double start = MinimiseOnInterval(nll, std::log(0.003), std::log(5.0), 40);
        const auto fit = FitContinuous([&](std::span<const double> x) { return nll(x[0]); }, {start}, {0.02});
        FullModel m = cur;
        m.axes[axis].lag_time_constant_s = std::exp(fit.x[0]);
        Candidate c = Make("servo_lag", m, fit.nll - base, 2);
        c.axis = axis;
        c.params["time_constant_s"] = m.axes[axis].lag_time_constant_s;
        c.stderr_["time_constant_s"] = fit.stderr_[0] * m.axes[axis].lag_time_constant_s;
        out.push_back(c);
    }
    if (!taken.count("velocity_limit:" + an)) {
        auto nll = [&](double v) {
            AxisModel m = now;
            m.v_max = v;
            return AxisNll(s, axis, m);
        };
        const double v = MinimiseOnInterval(nll, 0.002, vmax_cmd * 1.05, 50);
        const double f = nll(v), h = std::max(1e-4, 0.002 * v);
        const double curvature = (nll(v - h) - 2 * f + nll(v + h)) / (h * h);
        FullModel m = cur;
        m.axes[axis].v_max = v;
        Candidate c = Make("velocity_limit", m, f - base, 2);
        c.axis = axis;
        c.params["v_max"] = v;
        c.stderr_["v_max"] = curvature > 0 ? 1.0 / std::sqrt(curvature) : NAN;
        out.push_back(c);
    }
    if (!taken.count("stiction:" + an)) {
        // The threshold can only be told apart between commanded speeds that occur: try each gap.
        std::vector<double> speeds;
        for (std::size_t k = 1; k < g.t.size(); ++k) {
            const double v = std::abs(g.cmd[axis][k] - g.cmd[axis][k - 1]) / (g.t[k] - g.t[k - 1]);
            if (v > 1e-6) speeds.push_back(std::round(v * 1e5) / 1e5);
        }
        std::sort(speeds.begin(), speeds.end());
        speeds.erase(std::unique(speeds.begin(), speeds.end()), speeds.end());
        if (speeds.size() > 300) {  // many distinct speeds (ramps): quantiles are enough
            std::vector<double> q;
            for (int i = 0; i < 300; ++i) q.push_back(speeds[speeds.size() * i / 300]);
            q.push_back(speeds.back());
            speeds = q;
        }
        double best = now.v_min, best_nll = base, lo = 0.0, hi = 0.0;
        for (std::size_t i = 0; i < speeds.size(); ++i) {
            if (speeds[i] <= now.v_min) continue;
            const double below = i > 0 ? speeds[i - 1] : 0.0;
            AxisModel m = now;
            m.v_min = 0.5 * (below + speeds[i]) + 1e-9;
            m.v_min = std::max(m.v_min, now.v_min);
            const double v = AxisNll(s, axis, m);
            if (v < best_nll) {
                best_nll = v;
                best = m.v_min;
                lo = below;
                hi = speeds[i];
            }
        }
        if (best > now.v_min) {
            FullModel m = cur;
            m.axes[axis].v_min = best;
            Candidate c = Make("stiction", m, best_nll - base, 2);
            c.axis = axis;
            c.params["v_min"] = best;
            c.stderr_["v_min"] = (hi - lo) / std::sqrt(12.0);
            out.push_back(c);
        }
    }
    return out;
}

}  // namespace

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
    (void)kDegPerRad;
    return out;
}

std::optional<Candidate> RefitRangeEffect(DiagnoseState& s, const FullModel& cur, const std::string& name) {
    const ScanPrediction fit = s.Predict(cur.geometry, s.FitScans());
    const double base = ScanNll(s, fit, cur.range);
    if (name == "range_bias") return FitBias(s, fit, cur, base);
    if (name == "range_scale") return FitScaleEffect(s, fit, cur, base);
    if (name == "warmup_drift") return FitDrift(s, fit, cur, base);
    if (name == "noise_level") return FitNoise(s, fit, cur, base);
    return std::nullopt;
}

FullModel WithoutRangeEffect(const DiagnoseState& s, const FullModel& cur, const std::string& name) {
    FullModel m = cur;
    if (name == "range_bias") m.range.bias_m = s.Nominal().range_bias_m;
    if (name == "range_scale") m.range.scale = 0.0;
    if (name == "warmup_drift") m.range.drift_amplitude_m = 0.0;
    if (name == "noise_level") m.range.sd_m = s.Nominal().range_sd_m;
    return m;
}

}  // namespace sistr::experiments::diagnose
