// The identifiability gates (identifiability.hpp): what the recording holds that each effect's
// physics would leave, measured on the recording itself.
#include "identifiability.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "correlates.hpp"
#include "effect_fit_parts.hpp"
#include "encoder_motion.hpp"
#include "printf_text.hpp"
#include "sistr/diagnose/edge_displacement.hpp"

namespace sistr::diagnose {
namespace {

using Basis = std::vector<std::function<double(double)>>;

// The held-out share of y's variance that a least-squares combination of `basis` explains, as
// the smooth fit scores its candidates (each half fitted, the other scored, f = 1 - SS_held-out /
// SS about the training half's mean, clamped to [0, 1]): the table's own forms on a variable
// (a line in range: bias and scale; an exponential settling in time: the drift), against which
// a smooth function's share says what shape is left that no named form has.
double HeldOutFormFraction(const std::vector<double>& x, const std::vector<double>& y,
                           const std::vector<std::uint8_t>& fold, const Basis& basis) {
    const std::size_t k = basis.size();
    double ss_res = 0.0, ss_tot = 0.0;
    for (std::uint8_t train = 0; train < 2; ++train) {
        // Normal equations (k is 1 or 2), solved by Gaussian elimination.
        std::vector<double> a(k * k, 0.0), b(k, 0.0);
        double mean = 0.0, n = 0.0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (fold[i] != train || !std::isfinite(x[i])) continue;
            for (std::size_t r = 0; r < k; ++r) {
                const double fr = basis[r](x[i]);
                b[r] += fr * y[i];
                for (std::size_t c = 0; c < k; ++c) a[r * k + c] += fr * basis[c](x[i]);
            }
            mean += y[i];
            n += 1.0;
        }
        if (n < 2.0) return 0.0;
        mean /= n;
        for (std::size_t p = 0; p < k; ++p) {
            if (std::abs(a[p * k + p]) < 1e-12) return 0.0;
            for (std::size_t r = p + 1; r < k; ++r) {
                const double m = a[r * k + p] / a[p * k + p];
                for (std::size_t c = p; c < k; ++c) a[r * k + c] -= m * a[p * k + c];
                b[r] -= m * b[p];
            }
        }
        std::vector<double> w(k, 0.0);
        for (std::size_t p = k; p-- > 0;) {
            double v = b[p];
            for (std::size_t c = p + 1; c < k; ++c) v -= a[p * k + c] * w[c];
            w[p] = v / a[p * k + p];
        }
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (fold[i] == train || !std::isfinite(x[i])) continue;
            double g = 0.0;
            for (std::size_t r = 0; r < k; ++r) g += w[r] * basis[r](x[i]);
            ss_res += (y[i] - g) * (y[i] - g);
            ss_tot += (y[i] - mean) * (y[i] - mean);
        }
    }
    return ss_tot > 0.0 ? std::clamp(1.0 - ss_res / ss_tot, 0.0, 1.0) : 0.0;
}

Basis Constant() {
    return {[](double) { return 1.0; }};
}
Basis Line() {
    return {[](double) { return 1.0; }, [](double x) { return x; }};
}
// A constant and a settling exponential from t0, the warm-up drift's form.
std::vector<Basis> Settling(double t0) {
    std::vector<Basis> out;
    for (double tau : {0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0}) {
        out.push_back({[](double) { return 1.0; },
                       [t0, tau](double t) { return std::exp(-(t - t0) / tau); }});
    }
    return out;
}

// What is left on one variable after a model: the smooth function's held-out share, and the
// best of the table's forms on it.
struct Shape {
    double smooth = 0.0, forms = 0.0;
    double Excess() const { return std::max(0.0, smooth - forms); }
};

Shape ShapeOn(DiagnoseState& s, const FullModel& model, const std::vector<float>& residual_m,
              const DiagnosisRegion& region, ResidualVariable v, const std::vector<Basis>& forms) {
    const RegionSamples rs = SampleScanRegion(s, model, residual_m, region, kMaxCorrelateSamples);
    std::vector<double> y(rs.sample.size());
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = residual_m[rs.sample[i]];
    const std::vector<double> x = VariableAt(s, model, v, rs.sample);
    Shape shape;
    shape.smooth = FitSmooth(x, y, rs.fold, SmoothOptionsFor(v)).explained_fraction;
    for (const Basis& b : forms)
        shape.forms = std::max(shape.forms, HeldOutFormFraction(x, y, rs.fold, b));
    return shape;
}

std::string Share(double f) { return PrintfText("%.2f", f); }

}  // namespace

IdentifiabilityGates::IdentifiabilityGates(DiagnoseState& s, const FullModel& cur,
                                           const std::vector<float>& residual_m,
                                           const std::vector<ScanRegionStats>& regions)
    : s_(s), cur_(cur), residual_m_(residual_m) {
    // The effects gated on the residual's shape act on every reading, so the whole recording is
    // one of the spans they are tested over: a bias that fits a region where a thermal step has
    // settled spoils the readings before it, which no region holds.
    for (const ScanRegionStats& r : regions) regions_.push_back(r.region);
    if (s.HasScans()) {
        DiagnosisRegion all;
        all.t0 = s.Observations().t.front();
        all.t1 = s.Observations().t.back();
        all.beam0 = 0;
        all.beam1 = s.Observations().beams - 1;
        regions_.push_back(all);
    }
}

std::string IdentifiabilityGates::WhyNot(const Candidate& c) {
    switch (EffectOf(c.params)) {
        case Effect::kNoiseLevel:
            return NoiseIsNoise();
        case Effect::kRangeBias:
        case Effect::kRangeScale:
        case Effect::kWarmupDrift:
            return ShapeFits(c);
        case Effect::kMountMisalignment:
            return MountConstrained(c);
        case Effect::kPoseLatency:
            return MotionAcrossEdges(c);
        case Effect::kMixedPixels:
            return EdgesMisreadAlike();
        case Effect::kObscurant:
            return SmokeSignature(c);
        case Effect::kStiction:
            return EncodersStuck(c);
        default:
            return {};
    }
}

// A wider noise explains any pattern a little: named only over residuals no variable explains
// a real share of (spec 6.1's correlates of the current residual, the strongest of its regions).
std::string IdentifiabilityGates::NoiseIsNoise() {
    if (!strongest_) {
        strongest_ = Correlate{};
        for (const DiagnosisRegion& r : regions_) {
            const std::vector<Correlate> c = ScanCorrelates(s_, cur_, residual_m_, r);
            if (!c.empty() && c.front().explained_fraction > strongest_->explained_fraction)
                strongest_ = c.front();
        }
    }
    const double limit = s_.Nominal().identify.noise_max_explained_fraction;
    if (strongest_->explained_fraction < limit) return {};
    return "the residual is not noise: a smooth function of " +
           std::string(VariableName(strongest_->variable)) + " explains " +
           Share(strongest_->explained_fraction) + " of its variance (noise: under " +
           Share(limit) + ")";
}

// The named form must fit the shape: after the effect, what is left on its own variable beyond
// the table's forms there (a line in range, a settling exponential in time) is no bias, scale or
// drift, and is left to an empirical term.
std::string IdentifiabilityGates::ShapeFits(const Candidate& c) {
    std::vector<float> residual;
    FullModel model = c.model;
    s_.Evaluate(model, nullptr, &residual);
    const Effect effect = EffectOf(c.params);
    const double t0 = s_.Observations().t.front();
    struct Test {
        ResidualVariable v;
        std::vector<Basis> forms;
    };
    std::vector<Test> tests;
    if (effect != Effect::kWarmupDrift) tests.push_back({ResidualVariable::kRangeM, {Line()}});
    if (effect == Effect::kWarmupDrift) {
        tests.push_back({ResidualVariable::kTimeS, {Constant()}});
    } else {
        tests.push_back({ResidualVariable::kTimeS, Settling(t0)});
    }
    const double limit = s_.Nominal().identify.shape_max_excess_fraction;
    for (const Test& test : tests) {
        for (const DiagnosisRegion& r : regions_) {
            const Shape shape = ShapeOn(s_, model, residual, r, test.v, test.forms);
            if (shape.Excess() < limit) continue;
            return "its form does not fit the shape: after it a smooth function of " +
                   std::string(VariableName(test.v)) + " still explains " + Share(shape.smooth) +
                   " of the residual, the table's forms there " + Share(shape.forms) +
                   " (the excess must be under " + Share(limit) + ")";
        }
    }
    return {};
}

// A rotation of the mount moves ranges as the geometry says; a law of incidence or range that it
// only imitates is left behind in the residual after it.
std::string IdentifiabilityGates::MountConstrained(const Candidate& c) {
    std::vector<float> residual;
    FullModel model = c.model;
    s_.Evaluate(model, nullptr, &residual);
    const double limit = s_.Nominal().identify.mount_max_explained_fraction;
    for (const DiagnosisRegion& r : regions_) {
        const Shape incidence =
            ShapeOn(s_, model, residual, r, ResidualVariable::kIncidenceDeg, {Constant()});
        const Shape range = ShapeOn(s_, model, residual, r, ResidualVariable::kRangeM, {Line()});
        if (incidence.Excess() < limit && range.Excess() < limit) continue;
        const bool by_incidence = incidence.Excess() >= range.Excess();
        return "the geometry does not constrain it: after the rotation a smooth function of " +
               std::string(by_incidence ? "incidence_deg" : "range_m") + " still explains " +
               Share(by_incidence ? incidence.smooth : range.smooth) +
               " of the residual (a mount leaves under " + Share(limit) + ")";
    }
    return {};
}

// A latency shows only where the carriage moves across depth edges or slopes: the predictions
// it changes by more than the noise, at scans where the carriage moves over the latency's span.
std::string IdentifiabilityGates::MotionAcrossEdges(const Candidate& c) {
    const NominalModel::Identify& id = s_.Nominal().identify;
    const auto* latency = std::get_if<PoseLatencyParams>(&c.params);
    const double latency_s = latency != nullptr ? latency->latency_s : 0.0;
    const EncoderMotion motion(s_.Gantry(), s_.Nominal(), id.latency_motion_window_s);
    std::vector<std::uint32_t> scans;
    for (std::size_t i = 0; i < s_.FitScans().size(); i += 2) {
        const std::uint32_t k = s_.FitScans()[i];
        const double t = s_.Observations().t[k];
        if (motion.Sigmas(t - latency_s, t) >= id.latency_motion_sigmas) scans.push_back(k);
    }
    if (scans.empty()) {
        return PrintfText(
            "the carriage does not move over the latency's span: at no scan of the fit subset do "
            "the encoders, averaged over %.2f s, move by %.0f sd of their noise in %.0f ms",
            id.latency_motion_window_s, id.latency_motion_sigmas, 1e3 * std::abs(latency_s));
    }
    const ScanPrediction now = s_.Predict(cur_.geometry, scans);
    const ScanPrediction moved = s_.Predict(c.model.geometry, scans);
    const double visible = id.latency_moved_sigmas * cur_.range.sd_m;
    std::size_t changed = 0;
    for (std::size_t i = 0; i < now.true_m.size(); ++i) {
        const float a = now.true_m[i], b = moved.true_m[i];
        const bool hit_a = std::isfinite(a) && a < s_.Observations().max_range_m;
        const bool hit_b = std::isfinite(b) && b < s_.Observations().max_range_m;
        if (hit_a != hit_b || (hit_a && std::abs(a - b) > visible)) ++changed;
    }
    if (changed >= static_cast<std::size_t>(id.latency_min_moved)) return {};
    return PrintfText(
        "no motion across depth edges shows it: the latency moves %zu predicted ranges of "
        "the fit subset by %.0f sd or more (needs %d)",
        changed, id.latency_moved_sigmas, id.latency_min_moved);
}

// A footprint pulls the two beams beside a depth edge toward each other, on either side of the
// scan alike; a scale error of the beam angles moves every line of sight outward (or inward), so
// edge beams misread toward the fan's end they are on (edge_displacement.hpp). Read from the
// current model's residual (it has no footprint) over the fit subset, outside the fitted smoke.
std::string IdentifiabilityGates::EdgesMisreadAlike() {
    const NominalModel::Identify& id = s_.Nominal().identify;
    const ScanObservations& obs = s_.Observations();
    const auto beams = static_cast<std::size_t>(obs.beams);
    const ScanPrediction p = s_.Predict(cur_.geometry, s_.FitScans());
    const double middle_deg = 0.5 * (obs.beam_angle_deg.front() + obs.beam_angle_deg.back());
    std::vector<double> offset_deg(beams);
    for (std::size_t b = 0; b < beams; ++b) offset_deg[b] = obs.beam_angle_deg[b] - middle_deg;
    EdgeDisplacementTally tally(id.edge_step_m,
                                s_.Nominal().mixed_pixels.between_margin_sd * cur_.range.sd_m);
    std::vector<float> model_m(beams), residual_m(beams);
    for (std::size_t j = 0; j < p.scans.size(); ++j) {
        const std::size_t scan = p.scans[j];
        const double t = obs.t[scan], drift_m = cur_.range.Drift(t);
        for (std::size_t b = 0; b < beams; ++b) {
            const float r = p.true_m[j * beams + b];
            const bool hit = std::isfinite(r) && r < obs.max_range_m;
            const float m = obs.measured_m[scan * beams + b];
            const auto beam = static_cast<int>(b);
            const bool read =
                hit && m > 0.0f && !cur_.range.InSmoke(t, beam, obs.beam_angle_deg[b]);
            model_m[b] = hit ? r : NAN;
            residual_m[b] = read ? static_cast<float>(m - cur_.range.MeanWithDrift(r, drift_m) -
                                                      cur_.range.Offset(scan, beam))
                                 : NAN;
        }
        tally.AddScan(model_m, residual_m, offset_deg);
    }
    const EdgeDisplacement d = tally.Result();
    if (!d.OneWay(id.mixed_max_edge_asymmetry, id.mixed_edge_asymmetry_sigmas)) return {};
    return PrintfText(
        "the edges are not a footprint's: of %d beams misreading at depth edges, %.0f %% "
        "(weighted by the beam's angle from the scan's middle) read toward the fan's %s end, "
        "%.1f sd from the even split a footprint pulling both sides of an edge gives (named "
        "under %.0f %%); a scale error of the beam angles, or of the ranges, moves them so",
        d.misread, 50.0 * (1.0 + std::abs(d.asymmetry)), d.asymmetry > 0 ? "outer" : "inner",
        std::abs(d.sigmas), 50.0 * (1.0 + id.mixed_max_edge_asymmetry));
}

// Smoke returns from its volume, near the sensor and far short of the target, and never long; a
// geometric offset moves readings a little, both ways.
std::string IdentifiabilityGates::SmokeSignature(const Candidate& c) {
    const RangeModel& r = c.model.range;
    const ScanPrediction p = s_.Predict(cur_.geometry, s_.ScansBetween(r.t0, r.t1));
    const auto max_range_m = s_.Observations().max_range_m;
    const double margin = s_.Nominal().locate.short_sigmas * cur_.range.sd_m;
    std::vector<double> shortfall;
    std::size_t longer = 0;
    ForEachSmokeReading(s_, p, r, [&](float m, float tr) {
        if (m == 0.0f) return;
        if (!std::isfinite(tr) || tr >= max_range_m) {
            shortfall.push_back(1.0 - m / max_range_m);
        } else if (m < tr - margin) {
            shortfall.push_back((tr - m) / tr);
        } else if (m > tr + margin) {
            ++longer;
        }
    });
    const NominalModel::Identify& id = s_.Nominal().identify;
    if (shortfall.empty()) return {};  // lost returns alone: nothing geometric reads that way
    const double median = Median(shortfall);
    const double long_share =
        static_cast<double>(longer) / static_cast<double>(longer + shortfall.size());
    if (median >= id.smoke_min_shortfall && long_share < 0.5 * (1.0 - id.smoke_min_shortfall))
        return {};
    return PrintfText(
        "not smoke's signature: the short readings fall %.0f %% short of their targets (smoke's "
        "volume return: %.0f %% or more) and %.0f %% of the departing readings are long",
        100.0 * median, 100.0 * id.smoke_min_shortfall, 100.0 * long_share);
}

// Stiction leaves the axis where it was while the commands creep below v_min: where they do (and
// above the nominal minimum), the encoders must have stayed.
std::string IdentifiabilityGates::EncodersStuck(const Candidate& c) {
    const auto* p = std::get_if<StictionParams>(&c.params);
    if (p == nullptr) return {};
    const int axis = Index(p->axis);
    const GantrySeries& g = s_.Gantry();
    const std::vector<double> free = PredictAxis(g, axis, cur_.axes[axis]);
    const std::vector<double> stuck = PredictAxis(g, axis, c.model.axes[axis]);
    double predicted_free = 0.0, predicted_stuck = 0.0, measured = 0.0;
    std::size_t runs = 0;
    bool in_band = false;
    for (std::size_t k = 1; k < g.t.size(); ++k) {
        const double dt = g.t[k] - g.t[k - 1];
        const double step = g.cmd[axis][k] - g.cmd[axis][k - 1];
        const double speed = std::abs(step) / dt;
        const bool band = speed > 1e-9 && speed >= cur_.axes[axis].v_min && speed < p->v_min;
        if (band) {
            const double sign = step > 0 ? 1.0 : -1.0;
            predicted_free += sign * (free[k] - free[k - 1]);
            predicted_stuck += sign * (stuck[k] - stuck[k - 1]);
            measured += sign * (g.enc[axis][k] - g.enc[axis][k - 1]);
            if (!in_band) ++runs;
        }
        in_band = band;
    }
    const NominalModel::Identify& id = s_.Nominal().identify;
    const double shown = predicted_free - predicted_stuck;
    const double noise = s_.AxisSd(axis) * std::sqrt(2.0 * static_cast<double>(runs));
    if (!(shown > id.stiction_min_sigmas * noise)) {
        return PrintfText(
            "too little motion is commanded below v_min to show it: %.1f mm in %zu runs "
            "(needs %.0f encoder sd)",
            1e3 * shown, runs, id.stiction_min_sigmas);
    }
    const double moved = (measured - predicted_stuck) / shown;
    if (moved <= id.stiction_max_moved_fraction) return {};
    return PrintfText(
        "the encoders moved where the commands fell below v_min: %.0f %% of the motion "
        "commanded there (stuck: at most %.0f %%)",
        100.0 * moved, 100.0 * id.stiction_max_moved_fraction);
}

}  // namespace sistr::diagnose
