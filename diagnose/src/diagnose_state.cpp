#include "diagnose_state.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <thread>

#include "sistr/core/error.hpp"

namespace sistr::diagnose {
namespace {
std::string Seconds(double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%g s", v);
    return text;
}

// The continuous fits run on this many evenly spaced scans (the whole recording is scored before
// an effect is accepted): a cost of the optimiser's, which the acceptance on all the data does not
// depend on, so not a threshold of the model file.
constexpr std::size_t kFitScans = 360;
}  // namespace

bool SameGeometry(const GeometryParams& a, const GeometryParams& b) {
    return a.latency_s == b.latency_s && a.roll == b.roll && a.pitch == b.pitch && a.yaw == b.yaw &&
           a.divergence_rad == b.divergence_rad;
}

DiagnoseState::DiagnoseState(const recording::Recording& r, const NominalModel& nominal)
    : nominal_(nominal) {
    const std::string where = r.dir.string();
    if (r.gantry.size() < 2 || r.gantry.back().t - r.gantry.front().t < nominal.min_duration_s) {
        throw Error(
            where + ": too short to decide: the gantry data spans " +
            std::to_string(r.gantry.empty() ? 0.0 : r.gantry.back().t - r.gantry.front().t) +
            " s; diagnose needs at least " + Seconds(nominal.min_duration_s) +
            " (diagnose.min_duration_s)");
    }
    gantry_ = ToSeries(r.gantry);
    if (r.has_scans) {
        if (r.scans.Scans() < static_cast<std::size_t>(nominal.min_scans)) {
            throw Error((r.dir / "scans.csv").string() + ": too short to decide: " +
                        std::to_string(r.scans.Scans()) + " scans; diagnose needs at least " +
                        std::to_string(nominal.min_scans) + " (diagnose.min_scans)");
        }
        geometry_ = std::make_unique<ScanGeometry>(r);  // throws when there is no scene
        const recording::SensorInfo& s = r.metadata.sensor;
        obs_.beams = s.BeamCount();
        obs_.unit_m = recording::MetresPerUnit(s.units);
        obs_.max_range_m = s.max_range_m;
        obs_.t = r.scans.t;
        obs_.measured_m.resize(r.scans.ranges.size());
        for (std::size_t i = 0; i < r.scans.ranges.size(); ++i) {
            obs_.measured_m[i] = static_cast<float>(r.scans.ranges[i] * obs_.unit_m);
        }
        for (int b = 0; b < obs_.beams; ++b) obs_.beam_angle_deg.push_back(s.BeamAngleDeg(b));
        all_scans_.resize(r.scans.Scans());
        for (std::size_t i = 0; i < all_scans_.size(); ++i)
            all_scans_[i] = static_cast<std::uint32_t>(i);
        const std::size_t stride =
            std::max<std::size_t>(1, (all_scans_.size() + kFitScans - 1) / kFitScans);
        for (std::size_t i = 0; i < all_scans_.size(); i += stride)
            fit_scans_.push_back(static_cast<std::uint32_t>(i));
        // The pose sensitivity hardly changes with the small geometry effects: once, nominal,
        // each half of the scans on one of the machine's two cores.
        const std::size_t half = all_scans_.size() / 2;
        const std::vector<std::uint32_t> first(
            all_scans_.begin(), all_scans_.begin() + static_cast<std::ptrdiff_t>(half));
        const std::vector<std::uint32_t> second(
            all_scans_.begin() + static_cast<std::ptrdiff_t>(half), all_scans_.end());
        std::vector<float> sd2, alt2, share2;
        std::thread other([&] {
            geometry_->PoseSensitivity({}, second, nominal.encoder_sd_m, nominal.encoder_sd_rad,
                                       sd2, alt2, share2);
        });
        geometry_->PoseSensitivity({}, first, nominal.encoder_sd_m, nominal.encoder_sd_rad,
                                   pose_sd_, edge_alt_, edge_share_);
        other.join();
        pose_sd_.insert(pose_sd_.end(), sd2.begin(), sd2.end());
        edge_alt_.insert(edge_alt_.end(), alt2.begin(), alt2.end());
        edge_share_.insert(edge_share_.end(), share2.begin(), share2.end());
    }
}

FullModel DiagnoseState::NominalModelState() const {
    FullModel m;
    m.range.sd_m = nominal_.range_sd_m;
    m.range.bias_m = nominal_.range_bias_m;
    m.range.outlier_fraction = nominal_.outlier_fraction;
    for (int a = 0; a < 3; ++a) m.axes[a].v_min = nominal_.min_speed_mps[a];
    return m;
}

std::vector<std::uint32_t> DiagnoseState::ScansBetween(double t0, double t1) const {
    std::vector<std::uint32_t> out;
    for (std::uint32_t s : all_scans_) {
        if (obs_.t[s] >= t0 && obs_.t[s] <= t1) out.push_back(s);
    }
    return out;
}

double DiagnoseState::FitScale() const {
    return fit_scans_.empty()
               ? 1.0
               : static_cast<double>(all_scans_.size()) / static_cast<double>(fit_scans_.size());
}

ScanPrediction DiagnoseState::Predict(const GeometryParams& g,
                                      const std::vector<std::uint32_t>& scans) const {
    ScanPrediction p;
    p.scans = scans;
    std::vector<MixedPixelSpread> mixed;
    const SpreadRequest spread{nominal_.encoder_sd_m, nominal_.encoder_sd_rad, &mixed};
    geometry_->Predict(g, scans, p.true_m, geometry_->HasFoliage() ? &p.foliage : nullptr,
                       g.divergence_rad > 0.0 ? &spread : nullptr);
    const auto beams = static_cast<std::size_t>(obs_.beams);
    p.pose_sd_m.resize(p.true_m.size());
    p.edge_alt_m.resize(p.true_m.size());
    p.edge_share.resize(p.true_m.size());
    for (std::size_t j = 0; j < scans.size(); ++j) {
        const auto from = static_cast<std::ptrdiff_t>(scans[j] * beams);
        const auto to = static_cast<std::ptrdiff_t>(j * beams);
        std::copy_n(pose_sd_.begin() + from, beams, p.pose_sd_m.begin() + to);
        std::copy_n(edge_alt_.begin() + from, beams, p.edge_alt_m.begin() + to);
        std::copy_n(edge_share_.begin() + from, beams, p.edge_share.begin() + to);
    }
    // A footprint's mixed pixels move with the pose as no thin beam does.
    for (const MixedPixelSpread& m : mixed) {
        p.pose_sd_m[m.sample] = m.sd_m;
        p.edge_alt_m[m.sample] = m.alt_m;
        p.edge_share[m.sample] = m.share;
    }
    // The sensitivity is per encoder sample's noise; the scan's pose averages several.
    for (std::size_t j = 0; j < scans.size(); ++j) {
        const auto scale =
            static_cast<float>(std::sqrt(geometry_->InterpolationVariance(scans[j], g.latency_s)));
        for (std::size_t b = j * beams; b < (j + 1) * beams; ++b) {
            p.pose_sd_m[b] *= scale;
            p.edge_share[b] *= scale;
        }
    }
    // The footprint's own sampling error does not average with the encoder samples.
    for (const MixedPixelSpread& m : mixed) {
        p.pose_sd_m[m.sample] = std::hypot(p.pose_sd_m[m.sample], m.sampling_sd_m);
    }
    p.mixed = std::move(mixed);
    return p;
}

const ScanPrediction& DiagnoseState::FullPrediction(const GeometryParams& g) {
    if (!cached_geometry_ || !SameGeometry(*cached_geometry_, g)) {
        cached_full_ = Predict(g, all_scans_);
        cached_geometry_ = g;
    }
    return cached_full_;
}

std::size_t DiagnoseState::SampleCount() const {
    return obs_.measured_m.size() + gantry_.t.size() * kAxisCount;
}

Evaluation DiagnoseState::Evaluate(const FullModel& model, std::vector<float>* sample_nll,
                                   std::vector<float>* residual_m) {
    Evaluation e;
    if (HasScans()) {
        const ScanScore s =
            ScoreScans(obs_, FullPrediction(model.geometry), model.range, sample_nll, residual_m);
        e.scan_nll = s.nll;
        e.fit.has_scans = true;
        e.fit.scans = {s.n,
                       s.n_residual ? std::sqrt(s.sum_sq / static_cast<double>(s.n_residual)) : 0.0,
                       s.n ? s.nll / static_cast<double>(s.n) : 0.0};
    }
    double sum_sq = 0.0;
    std::size_t n = 0;
    for (int a = 0; a < kAxisCount; ++a) {
        const AxisScore s = ScoreAxis(gantry_, a, model.axes[a], AxisSd(a));
        e.gantry_nll += s.nll;
        if (a < 3) sum_sq += s.sum_sq;  // rms over the linear axes, in metres
        n += s.n;
    }
    e.fit.gantry = {n, std::sqrt(sum_sq / static_cast<double>(std::max<std::size_t>(1, n / 2))),
                    n ? e.gantry_nll / static_cast<double>(n) : 0.0};
    return e;
}

}  // namespace sistr::diagnose
