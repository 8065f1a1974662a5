#include "scan_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sistr/core/error.hpp"

namespace sistr::experiments::diagnose {
namespace {

recording::Scene SolidsOnly(const recording::Recording& r) {
    if (!r.scene) {
        throw Error((r.dir / "recording.json").string() +
                    ": field 'scene': missing; diagnose predicts the scans from the scene, and a recording "
                    "without one (from the field) has nothing to predict them from");
    }
    recording::Scene scene = *r.scene;
    scene.foliage.clear();
    return scene;
}

// The part of a ray inside an axis-aligned box, [t_in, t_out]; false when it misses.
bool Slab(const Eigen::Vector3d& o, const Eigen::Vector3d& d, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
          double& t_in, double& t_out) {
    t_in = 0.0;
    t_out = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (std::abs(d[k]) < 1e-15) {
            if (o[k] < lo[k] || o[k] > hi[k]) return false;
            continue;
        }
        double a = (lo[k] - o[k]) / d[k], b = (hi[k] - o[k]) / d[k];
        if (a > b) std::swap(a, b);
        t_in = std::max(t_in, a);
        t_out = std::min(t_out, b);
    }
    return t_out > t_in;
}

}  // namespace

ScanGeometry::ScanGeometry(const recording::Recording& recording)
    : scan_t_(recording.scans.t),
      sensor_(recording.metadata.sensor),
      beams_(recording.metadata.sensor.BeamCount()),
      reach_m_(recording.metadata.sensor.max_range_m + 0.1),
      caster_(SolidsOnly(recording)),
      foliage_(recording.scene->foliage) {
    for (int b = 0; b < beams_; ++b) beam_dirs_s_.push_back(sensor_.BeamDirection(b));
    gantry_t_.reserve(recording.gantry.size());
    encoder_.reserve(recording.gantry.size());
    for (const GantrySample& g : recording.gantry) {
        gantry_t_.push_back(g.t);
        encoder_.push_back(g.encoder);
    }
}

Pose ScanGeometry::CarriageAt(std::size_t scan, double latency_s) const {
    const double t = std::clamp(scan_t_[scan] - latency_s, gantry_t_.front(), gantry_t_.back());
    const auto it = std::upper_bound(gantry_t_.begin(), gantry_t_.end(), t);
    if (it == gantry_t_.end()) return encoder_.back();
    const std::size_t k = static_cast<std::size_t>(it - gantry_t_.begin());
    if (k == 0) return encoder_.front();
    const double s = (t - gantry_t_[k - 1]) / (gantry_t_[k] - gantry_t_[k - 1]);
    return Interpolate(encoder_[k - 1], encoder_[k], s);
}

void ScanGeometry::Predict(const GeometryParams& params, std::span<const std::uint32_t> scans, std::vector<float>& out,
                           std::vector<FoliageCrossing>* foliage) const {
    const auto beams = static_cast<std::size_t>(beams_);
    out.assign(scans.size() * beams, std::numeric_limits<float>::infinity());
    if (foliage != nullptr) foliage->clear();
    const Eigen::Isometry3d mount = sensor_.mount.Transform();
    Eigen::Isometry3d T_cs = mount;
    T_cs.linear() = mount.linear() * RotationFromRpy(params.roll, params.pitch, params.yaw);
    const double first = sensor_.BeamAngleDeg(0) * M_PI / 180.0, step = sensor_.res_deg * M_PI / 180.0;
    std::vector<Eigen::Vector3d> dirs(beams);
    std::vector<sensor::SurfaceHit> hits(beams);
    std::mt19937_64 unused(1);  // solids only: the caster draws nothing
    // A footprint straddling a depth edge returns the mean of what it covers. The footprint is a
    // uniform disc of the divergence (full angle): seven rays, the centre and six at 0.74 of the
    // radius (the centroids of seven equal-area cells). Their directions in S, once per call.
    std::vector<Eigen::Vector3d> footprint;
    if (params.divergence_rad > 0.0) {
        const double ring = 0.74 * params.divergence_rad / 2.0;
        for (std::size_t b = 0; b < beams; ++b) {
            const double phi = first + static_cast<double>(b) * step;
            for (int k = 0; k < 6; ++k) {
                const double a = phi + ring * std::cos(k * M_PI / 3), e = ring * std::sin(k * M_PI / 3);
                footprint.emplace_back(std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e), std::sin(e));
            }
        }
    }
    for (std::size_t j = 0; j < scans.size(); ++j) {
        const Eigen::Isometry3d T_ws = CarriageAt(scans[j], params.latency_s).Transform() * T_cs;
        const Eigen::Matrix3d R = T_ws.linear();
        const Eigen::Vector3d o = T_ws.translation();
        for (std::size_t b = 0; b < beams; ++b) dirs[b] = R * beam_dirs_s_[b];
        sensor::BeamFan fan{o, R, first, step, dirs};
        caster_.CastFan(fan, reach_m_, unused, hits);
        float* row = out.data() + j * beams;
        for (std::size_t b = 0; b < beams; ++b) {
            if (std::isfinite(hits[b].range_m)) row[b] = static_cast<float>(hits[b].range_m);
        }
        if (params.divergence_rad > 0.0) {
            for (std::size_t b = 0; b < beams; ++b) {
                double sum = std::isfinite(hits[b].range_m) ? hits[b].range_m : 0.0;
                int n = std::isfinite(hits[b].range_m) ? 1 : 0;
                for (int k = 0; k < 6; ++k) {
                    const double r = caster_.Cast(o, R * footprint[b * 6 + static_cast<std::size_t>(k)], reach_m_, unused).range_m;
                    if (std::isfinite(r)) {
                        sum += r;
                        ++n;
                    }
                }
                // Most of the footprint on a surface: a return at the mean; else none.
                row[b] = n >= 4 ? static_cast<float>(sum / n) : std::numeric_limits<float>::infinity();
            }
        }
        if (foliage != nullptr && !foliage_.empty()) {
            for (std::size_t b = 0; b < beams; ++b) {
                const double limit = std::isfinite(row[b]) ? row[b] : reach_m_;
                for (const recording::SceneFoliage& f : foliage_) {
                    double t_in = 0.0, t_out = 0.0;
                    if (!Slab(o, dirs[b], f.min, f.max, t_in, t_out) || t_in >= limit) continue;
                    foliage->push_back({static_cast<std::uint32_t>(j * beams + b), static_cast<float>(t_in),
                                        static_cast<float>(std::min(t_out, limit)), static_cast<float>(f.hit_per_m)});
                }
            }
        }
    }
}

void ScanGeometry::PoseSensitivity(const GeometryParams& params, std::span<const std::uint32_t> scans, double sd_m,
                                   double sd_rad, std::vector<float>& out, std::vector<float>& edge_alt_m,
                                   std::vector<float>& edge_share) const {
    const auto beams = static_cast<std::size_t>(beams_);
    out.assign(scans.size() * beams, 0.0f);
    edge_alt_m.assign(scans.size() * beams, std::numeric_limits<float>::quiet_NaN());
    edge_share.assign(scans.size() * beams, 0.0f);
    std::vector<int> jumps(beams);
    Eigen::Isometry3d T_cs = sensor_.mount.Transform();
    T_cs.linear() = T_cs.linear() * RotationFromRpy(params.roll, params.pitch, params.yaw);
    const double first = sensor_.BeamAngleDeg(0) * M_PI / 180.0, step = sensor_.res_deg * M_PI / 180.0;
    std::vector<Eigen::Vector3d> dirs(beams);
    std::vector<sensor::SurfaceHit> centre(beams), moved(beams);
    std::vector<double> sum(beams);
    std::mt19937_64 unused(1);
    auto cast = [&](const Pose& carriage, std::vector<sensor::SurfaceHit>& hits) {
        const Eigen::Isometry3d T_ws = carriage.Transform() * T_cs;
        const Eigen::Matrix3d R = T_ws.linear();
        for (std::size_t b = 0; b < beams; ++b) dirs[b] = R * beam_dirs_s_[b];
        caster_.CastFan(sensor::BeamFan{T_ws.translation(), R, first, step, dirs}, reach_m_, unused, hits);
    };
    for (std::size_t j = 0; j < scans.size(); ++j) {
        const Pose carriage = CarriageAt(scans[j], params.latency_s);
        cast(carriage, centre);
        std::fill(sum.begin(), sum.end(), 0.0);
        std::fill(jumps.begin(), jumps.end(), 0);
        for (int k = 0; k < 2 * kAxisCount; ++k) {
            Pose p = carriage;
            p.values[k / 2] += (k % 2 ? -1.0 : 1.0) * (k / 2 < 3 ? sd_m : sd_rad);
            cast(p, moved);
            for (std::size_t b = 0; b < beams; ++b) {
                const double a = centre[b].range_m, m = moved[b].range_m;
                if (std::isfinite(a) != std::isfinite(m) || (std::isfinite(a) && std::abs(m - a) > 0.05)) {
                    ++jumps[b];
                    edge_alt_m[j * beams + b] = static_cast<float>(m);  // +inf: nothing there
                    continue;
                }
                // Half for the two signs; 2/3 because a scan's pose interpolates two encoder
                // samples, whose noises average: E[(1-s)^2 + s^2] = 2/3 over the sample interval.
                if (std::isfinite(a)) sum[b] += 0.5 * (2.0 / 3.0) * (m - a) * (m - a);
            }
        }
        for (std::size_t b = 0; b < beams; ++b) {
            out[j * beams + b] = static_cast<float>(std::sqrt(sum[b]));
            // Half the perturbations that crossed are the chance the true pose was across.
            if (jumps[b] > 0) edge_share[j * beams + b] = static_cast<float>(0.5 * jumps[b] / (2.0 * kAxisCount) + 0.05);
        }
    }
}

}  // namespace sistr::experiments::diagnose
