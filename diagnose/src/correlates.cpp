// Spec 6.1's correlates (correlates.hpp): the variables at a region's samples and the smooth fit
// of the residual against each.
#include "correlates.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace sistr::diagnose {
namespace {

// Residuals beyond this many of the model's range sd are left out of the correlates: a reading
// across a depth edge or an outlier the likelihood tolerates is no function of any variable, and
// a few of them would set the variance a pattern is a share of.
constexpr double kOutlierSd = 5.0;

// The carriage's speed over +-this around the sample: the encoders' 1 mm noise differenced over
// one scan period (13 ms) would be 0.1 m/s of noise; over 0.2 s it is 7 mm/s.
constexpr double kSpeedHalfWindowS = 0.1;

std::vector<Correlate> Sorted(std::vector<Correlate> c) {
    std::stable_sort(c.begin(), c.end(), [](const Correlate& a, const Correlate& b) {
        return a.explained_fraction > b.explained_fraction;
    });
    return c;
}

// Index of the time in `t` (sorted) nearest `u`.
std::size_t Nearest(const std::vector<double>& t, double u) {
    const auto it = std::lower_bound(t.begin(), t.end(), u);
    if (it == t.begin()) return 0;
    if (it == t.end()) return t.size() - 1;
    const auto k = static_cast<std::size_t>(it - t.begin());
    return u - t[k - 1] < t[k] - u ? k - 1 : k;
}

constexpr ResidualVariable kGantryVariables[] = {
    ResidualVariable::kTimeS, ResidualVariable::kSpeedMps, ResidualVariable::kX,
    ResidualVariable::kY,     ResidualVariable::kZ,        ResidualVariable::kRoll,
    ResidualVariable::kPitch, ResidualVariable::kYaw};

}  // namespace

SmoothFitOptions SmoothOptionsFor(ResidualVariable variable) {
    SmoothFitOptions o;
    o.periodic = variable == ResidualVariable::kBeam;
    return o;
}

RegionSamples SampleScanRegion(const DiagnoseState& s, const FullModel& model,
                               const std::vector<float>& residual_m, const DiagnosisRegion& r,
                               std::size_t max_samples) {
    const double limit = kOutlierSd * model.range.sd_m;
    RegionSamples out;
    if (r.channel != Channel::kScans || !r.beam0 || !r.beam1) return out;
    const ScanObservations& obs = s.Observations();
    const auto beams = static_cast<std::size_t>(obs.beams);
    const auto first = static_cast<std::size_t>(std::lower_bound(obs.t.begin(), obs.t.end(), r.t0) -
                                                obs.t.begin());
    const auto last = static_cast<std::size_t>(std::upper_bound(obs.t.begin(), obs.t.end(), r.t1) -
                                               obs.t.begin());
    if (last <= first) return out;
    const auto b0 = static_cast<std::size_t>(std::max(0, *r.beam0));
    const auto b1 = std::min(beams - 1, static_cast<std::size_t>(std::max(0, *r.beam1)));
    const std::size_t per_scan = b1 >= b0 ? b1 - b0 + 1 : 0;
    const std::size_t scans = last - first;
    std::size_t stride = 1;
    if (max_samples > 0 && per_scan > 0)
        stride = std::max<std::size_t>(1, (scans * per_scan + max_samples - 1) / max_samples);
    std::uint8_t half = 0;
    for (std::size_t scan = first; scan < last; scan += stride, half ^= 1) {
        for (std::size_t b = b0; b <= b1 && per_scan > 0; ++b) {
            const std::size_t i = scan * beams + b;
            if (!std::isfinite(residual_m[i]) || std::abs(residual_m[i]) > limit) continue;
            out.sample.push_back(static_cast<std::uint32_t>(i));
            out.fold.push_back(half);
        }
    }
    return out;
}

std::vector<double> VariableAt(DiagnoseState& s, const FullModel& model, ResidualVariable v,
                               std::span<const std::uint32_t> samples) {
    const ScanObservations& obs = s.Observations();
    const auto beams = static_cast<std::uint32_t>(obs.beams);
    std::vector<double> out(samples.size(), std::numeric_limits<double>::quiet_NaN());
    const double latency = model.geometry.latency_s;
    if (v == ResidualVariable::kRangeM) {
        const ScanPrediction& p = s.FullPrediction(model.geometry);
        for (std::size_t i = 0; i < samples.size(); ++i) out[i] = p.true_m[samples[i]];
        return out;
    }
    // Per scan, computed once for the scans the samples are in (they come scan by scan).
    std::uint32_t scan_done = std::numeric_limits<std::uint32_t>::max();
    double per_scan = 0.0;
    std::vector<float> incidence;
    // Incidence is cast for the samples' beams only (four rays more each).
    int beam_lo = obs.beams, beam_hi = -1;
    for (std::uint32_t i : samples) {
        beam_lo = std::min(beam_lo, static_cast<int>(i % beams));
        beam_hi = std::max(beam_hi, static_cast<int>(i % beams));
    }
    for (std::size_t i = 0; i < samples.size(); ++i) {
        const std::uint32_t scan = samples[i] / beams, beam = samples[i] % beams;
        if (v == ResidualVariable::kBeam) {
            out[i] = beam;
            continue;
        }
        if (scan != scan_done) {
            scan_done = scan;
            const double t = obs.t[scan];
            if (v == ResidualVariable::kIncidenceDeg) {
                s.Geometry().IncidenceDeg(model.geometry, scan, beam_lo, beam_hi, incidence);
            } else if (v == ResidualVariable::kTimeS) {
                per_scan = t;
            } else if (v == ResidualVariable::kSpeedMps) {
                const std::size_t a = Nearest(obs.t, t - kSpeedHalfWindowS),
                                  b = Nearest(obs.t, t + kSpeedHalfWindowS);
                const double dt = obs.t[b] - obs.t[a];
                per_scan = dt > 0.0 ? (s.Geometry().CarriageAt(b, latency).Translation() -
                                       s.Geometry().CarriageAt(a, latency).Translation())
                                              .norm() /
                                          dt
                                    : 0.0;
            } else {
                const auto axis =
                    static_cast<std::size_t>(v) - static_cast<std::size_t>(ResidualVariable::kX);
                per_scan = s.Geometry().CarriageAt(scan, latency).values[axis];
            }
        }
        out[i] = v == ResidualVariable::kIncidenceDeg ? incidence[beam] : per_scan;
    }
    return out;
}

std::vector<Correlate> ScanCorrelates(DiagnoseState& s, const FullModel& model,
                                      const std::vector<float>& residual_m,
                                      const DiagnosisRegion& r) {
    const RegionSamples rs = SampleScanRegion(s, model, residual_m, r, kMaxCorrelateSamples);
    std::vector<double> y(rs.sample.size());
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = residual_m[rs.sample[i]];
    std::vector<Correlate> out;
    for (int k = 0; k < kResidualVariableCount; ++k) {
        const auto v = static_cast<ResidualVariable>(k);
        const std::vector<double> x = VariableAt(s, model, v, rs.sample);
        out.push_back({v, FitSmooth(x, y, rs.fold, SmoothOptionsFor(v)).explained_fraction});
    }
    return Sorted(std::move(out));
}

std::vector<Correlate> GantryCorrelates(const DiagnoseState& s,
                                        const std::vector<std::vector<float>>& axis_residuals,
                                        const DiagnosisRegion& r) {
    const GantrySeries& g = s.Gantry();
    const std::optional<Axis> axis = r.axis ? AxisFromName(*r.axis) : std::nullopt;
    if (!axis) return {};
    const std::vector<float>& residual = axis_residuals[static_cast<std::size_t>(Index(*axis))];
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < g.t.size(); ++i)
        if (g.t[i] >= r.t0 && g.t[i] <= r.t1 && std::isfinite(residual[i])) rows.push_back(i);
    const std::size_t stride = std::max<std::size_t>(1, rows.size() / kMaxCorrelateSamples + 1);
    std::vector<double> y;
    std::vector<std::uint8_t> fold;
    std::map<ResidualVariable, std::vector<double>> x;
    for (std::size_t k = 0; k < rows.size(); k += stride) {
        const std::size_t i = rows[k];
        y.push_back(residual[i]);
        fold.push_back(static_cast<std::uint8_t>((k / stride) % 2));
        x[ResidualVariable::kTimeS].push_back(g.t[i]);
        const std::size_t a = Nearest(g.t, g.t[i] - kSpeedHalfWindowS),
                          b = Nearest(g.t, g.t[i] + kSpeedHalfWindowS);
        double d2 = 0.0;
        for (int c = 0; c < 3; ++c) d2 += std::pow(g.enc[c][b] - g.enc[c][a], 2);
        x[ResidualVariable::kSpeedMps].push_back(g.t[b] > g.t[a] ? std::sqrt(d2) / (g.t[b] - g.t[a])
                                                                 : 0.0);
        for (int c = 0; c < kAxisCount; ++c) {
            const auto v =
                static_cast<ResidualVariable>(static_cast<int>(ResidualVariable::kX) + c);
            x[v].push_back(g.enc[static_cast<std::size_t>(c)][i]);
        }
    }
    std::vector<Correlate> out;
    for (ResidualVariable v : kGantryVariables)
        out.push_back({v, FitSmooth(x[v], y, fold, SmoothOptionsFor(v)).explained_fraction});
    return Sorted(std::move(out));
}

}  // namespace sistr::diagnose
