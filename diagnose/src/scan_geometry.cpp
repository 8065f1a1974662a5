#include "scan_geometry.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "sistr/core/error.hpp"

namespace sistr::diagnose {
namespace {

recording::Scene SolidsOnly(const recording::Recording& r) {
    if (!r.scene) {
        throw Error(
            (r.dir / "recording.json").string() +
            ": field 'scene': missing; diagnose predicts the scans from the scene, and a recording "
            "without one (from the field) has nothing to predict them from");
    }
    recording::Scene scene = *r.scene;
    scene.foliage.clear();
    return scene;
}

// How a range moves under one sd of each pose component, both signs: the root sum of half the
// squared changes; a change over 5 cm is not a slope but a jump across a depth edge, counted
// apart with the range it jumps to (+inf: nothing there).
struct PoseSpread {
    double sum = 0.0;
    int jumps = 0;
    double alt_m = std::numeric_limits<double>::quiet_NaN();

    void Add(double centre, double moved) {
        if (std::isfinite(centre) != std::isfinite(moved) ||
            (std::isfinite(centre) && std::abs(moved - centre) > 0.05)) {
            ++jumps;
            alt_m = moved;
            return;
        }
        if (std::isfinite(centre)) sum += 0.5 * (moved - centre) * (moved - centre);
    }
    float Sd() const { return static_cast<float>(std::sqrt(sum)); }
    // Half the perturbations that crossed are the chance the true pose was across.
    float Share() const {
        return jumps > 0 ? static_cast<float>(0.5 * jumps / (2.0 * kAxisCount) + 0.05) : 0.0f;
    }
};

// The part of a ray inside an axis-aligned box, [t_in, t_out]; false when it misses.
bool Slab(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
          const Eigen::Vector3d& min, const Eigen::Vector3d& max, double& t_in, double& t_out) {
    // Raw arrays: Eigen's element access is a call each in the sanitizer build (-O1), where this
    // loop over every beam and foliage volume was a fifth of a diagnosis.
    const double *o = origin.data(), *d = direction.data(), *lo = min.data(), *hi = max.data();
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

std::vector<ScanGeometry::SampleWeight> ScanGeometry::Weights(std::size_t scan,
                                                              double latency_s) const {
    std::vector<SampleWeight> w;
    const auto add = [&w](std::size_t sample, double weight) {
        for (SampleWeight& e : w) {
            if (e.sample == sample) {
                e.weight += weight;
                return;
            }
        }
        if (weight > 0.0) w.push_back({sample, weight});
    };
    // Linear interpolation at time u, with weight `share`.
    const auto interpolate = [&](double u, double share) {
        u = std::clamp(u, gantry_t_.front(), gantry_t_.back());
        const auto it = std::upper_bound(gantry_t_.begin(), gantry_t_.end(), u);
        if (it == gantry_t_.end()) return add(gantry_t_.size() - 1, share);
        const auto k = static_cast<std::size_t>(it - gantry_t_.begin());
        if (k == 0) return add(0, share);
        const double s = (u - gantry_t_[k - 1]) / (gantry_t_[k] - gantry_t_[k - 1]);
        add(k - 1, share * (1.0 - s));
        add(k, share * s);
    };
    const double t = scan_t_[scan] - latency_s;
    const auto it = std::upper_bound(gantry_t_.begin(), gantry_t_.end(), t);
    const auto k = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
        it - gantry_t_.begin(), 1, static_cast<std::ptrdiff_t>(gantry_t_.size()) - 1));
    const double half = gantry_t_.size() > 1 ? 0.5 * (gantry_t_[k] - gantry_t_[k - 1]) : 0.0;
    interpolate(t - half, 0.5);
    interpolate(t + half, 0.5);
    return w;
}

Pose ScanGeometry::CarriageAt(std::size_t scan, double latency_s) const {
    Pose p;
    for (const SampleWeight& w : Weights(scan, latency_s)) {
        for (int a = 0; a < kAxisCount; ++a) {
            p.values[static_cast<std::size_t>(a)] +=
                w.weight * encoder_[w.sample].values[static_cast<std::size_t>(a)];
        }
    }
    return p;
}

double ScanGeometry::InterpolationVariance(std::size_t scan, double latency_s) const {
    double v = 0.0;
    for (const SampleWeight& w : Weights(scan, latency_s)) v += w.weight * w.weight;
    return v;
}

void ScanGeometry::Predict(const GeometryParams& params, std::span<const std::uint32_t> scans,
                           std::vector<float>& out, std::vector<FoliageCrossing>* foliage,
                           const SpreadRequest* spread) const {
    const auto beams = static_cast<std::size_t>(beams_);
    out.assign(scans.size() * beams, std::numeric_limits<float>::infinity());
    if (foliage != nullptr) foliage->clear();
    const Eigen::Isometry3d mount = sensor_.mount.Transform();
    Eigen::Isometry3d T_cs = mount;
    T_cs.linear() = mount.linear() * RotationFromRpy(params.roll, params.pitch, params.yaw);
    const double first = sensor_.BeamAngleDeg(0) * M_PI / 180.0,
                 step = sensor_.res_deg * M_PI / 180.0;
    std::vector<Eigen::Vector3d> dirs(beams);
    std::vector<sensor::SurfaceHit> hits(beams), ring_hits(beams);
    std::mt19937_64 unused(1);  // solids only: the caster draws nothing
    // A footprint straddling a depth edge returns the mean of what it covers. The footprint is a
    // uniform disc of the divergence (full angle): seven rays, the centre and six at 0.74 of the
    // radius (the centroids of seven equal-area cells). Their directions in S, once per call.
    std::vector<Eigen::Vector3d> footprint;
    constexpr std::size_t kRing = 6;
    const double ring = 0.74 * params.divergence_rad / 2.0;  // the ring rays' angle off the beam
    if (params.divergence_rad > 0.0) {
        for (std::size_t b = 0; b < beams; ++b) {
            const double phi = first + static_cast<double>(b) * step;
            for (std::size_t k = 0; k < kRing; ++k) {
                const double ang = static_cast<double>(k) * M_PI / 3;
                const double a = phi + ring * std::cos(ang), e = ring * std::sin(ang);
                footprint.emplace_back(std::sin(a) * std::cos(e), -std::cos(a) * std::cos(e),
                                       std::sin(e));
            }
        }
    }
    // The footprint's range: the mean over its rays that hit, when most do; else no return.
    // `mixed`: its rays straddle a depth edge (some off every surface, or two opposite rays off
    // the line through the centre: a slope, even at grazing incidence, keeps them on it).
    // `spread_out`: its nearest and farthest rays' ranges, and its sampling error: seven rays
    // estimate the mean over the disc only to within the spread of their ranges over the square
    // root of their number. At an edge a metre deep that is centimetres, and so is how far the
    // true footprint's energy profile (uniform, Gaussian) moves the mean: a mixed pixel's
    // prediction is that uncertain, not exact.
    struct FootprintSpread {
        double sampling_sd = 0.0, near = 0.0, far = 0.0;
    };
    // `cast_ring`: the ring's ranges already cast (a whole scan's, by fans), else cast here
    // among the primitives `among` (SceneCaster::BundleCandidates).
    const auto footprint_range = [&](const Eigen::Vector3d& o, const Eigen::Matrix3d& R,
                                     std::size_t b, double centre, bool* mixed,
                                     FootprintSpread* spread_out,
                                     const std::array<double, kRing>* cast_ring,
                                     const std::vector<std::uint32_t>* among) {
        std::array<double, kRing> ring{};
        double sum = std::isfinite(centre) ? centre : 0.0;
        int n = std::isfinite(centre) ? 1 : 0;
        for (std::size_t k = 0; k < kRing; ++k) {
            ring[k] =
                cast_ring != nullptr
                    ? (*cast_ring)[k]
                    : caster_.CastAmong(*among, o, R * footprint[b * kRing + k], reach_m_, unused)
                          .range_m;
            if (std::isfinite(ring[k])) {
                sum += ring[k];
                ++n;
            }
        }
        constexpr int kAll = static_cast<int>(kRing) + 1;
        if (mixed != nullptr) {
            *mixed = n > 0 && n < kAll;
            for (std::size_t k = 0; k < kRing / 2 && n == kAll; ++k) {
                *mixed = *mixed || std::abs(ring[k] + ring[k + kRing / 2] - 2 * centre) > 0.05;
            }
        }
        if (2 * n < kAll) return std::numeric_limits<double>::infinity();
        const double mean = sum / n;
        if (spread_out != nullptr) {
            double squares = 0.0, near = std::numeric_limits<double>::infinity(), far = 0.0;
            const auto add = [&](double r) {
                if (!std::isfinite(r)) return;
                squares += (r - mean) * (r - mean);
                near = std::min(near, r);
                far = std::max(far, r);
            };
            add(centre);
            for (double r : ring) add(r);
            *spread_out = {std::sqrt(squares / n / n), near, far};
        }
        return mean;
    };
    // A mixed pixel under one sd of each pose component, as PoseSensitivity does for thin beams.
    // A rotation of the carriage by one sd turns every ray by that angle and moves the sensor by
    // at most that angle times its lever arm, so the 84 rays form a narrow bundle: the primitives
    // it may meet are culled once a pixel (the same ranges as casting among all of them).
    double ring_angle = 0.0;  // the ring rays' largest angle off their beam
    for (std::size_t k = 0; k < footprint.size() && k < kRing; ++k) {
        ring_angle = std::max(ring_angle,
                              std::acos(std::clamp(footprint[k].dot(beam_dirs_s_[0]), -1.0, 1.0)));
    }
    // The sensor poses of one scan's carriage moved by one sd of each component, both signs:
    // shared by all the scan's mixed pixels, made when the first of them needs them.
    std::array<Eigen::Isometry3d, 2 * kAxisCount> moved;
    std::size_t moved_for = std::numeric_limits<std::size_t>::max();
    std::vector<std::uint32_t> among;
    const auto add_spread = [&](std::size_t j, std::size_t b, double a, const FootprintSpread& f,
                                const Eigen::Isometry3d& T0) {
        if (moved_for != j) {
            const Pose carriage = CarriageAt(scans[j], params.latency_s);
            for (int k = 0; k < 2 * kAxisCount; ++k) {
                Pose p = carriage;
                p.values[static_cast<std::size_t>(k / 2)] +=
                    (k % 2 ? -1.0 : 1.0) * (k / 2 < 3 ? spread->sd_m : spread->sd_rad);
                moved[static_cast<std::size_t>(k)] = p.Transform() * T_cs;
            }
            moved_for = j;
        }
        const sensor::RayBundle bundle{
            T0.translation(), T0.linear() * beam_dirs_s_[b],
            std::max(spread->sd_m, spread->sd_rad * T_cs.translation().norm()) * (1.0 + 1e-6) +
                1e-9,
            (ring_angle + spread->sd_rad) * (1.0 + 1e-6) + 1e-9};
        caster_.BundleCandidates(bundle, reach_m_, among);
        PoseSpread moves;
        for (const Eigen::Isometry3d& T : moved) {
            const double centre = caster_
                                      .CastAmong(among, T.translation(),
                                                 T.linear() * beam_dirs_s_[b], reach_m_, unused)
                                      .range_m;
            moves.Add(a, footprint_range(T.translation(), T.linear(), b, centre, nullptr, nullptr,
                                         nullptr, &among));
        }
        spread->out->push_back({static_cast<std::uint32_t>(j * beams + b), moves.Sd(),
                                static_cast<float>(moves.alt_m), moves.Share(),
                                static_cast<float>(f.sampling_sd), static_cast<float>(f.near),
                                static_cast<float>(f.far)});
    };
    if (spread != nullptr) spread->out->clear();
    // The ring rays of every beam with the same ring index k form a fan within the ring's angle
    // of the scan plane: cast them as one (culled as CastFan culls; the same ranges as Cast's).
    const double ring_spread = ring * (1.0 + 1e-6) + 1e-12;
    std::vector<Eigen::Vector3d> ring_dirs(params.divergence_rad > 0.0 ? beams : 0);
    std::vector<std::array<double, kRing>> ring_ranges(params.divergence_rad > 0.0 ? beams : 0);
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
            for (std::size_t k = 0; k < kRing; ++k) {
                for (std::size_t b = 0; b < beams; ++b) ring_dirs[b] = R * footprint[b * kRing + k];
                caster_.CastFan(sensor::BeamFan{o, R, first, step, ring_dirs, ring_spread},
                                reach_m_, unused, ring_hits);
                for (std::size_t b = 0; b < beams; ++b) ring_ranges[b][k] = ring_hits[b].range_m;
            }
            for (std::size_t b = 0; b < beams; ++b) {
                bool mixed = false;
                FootprintSpread f;
                const double r =
                    footprint_range(o, R, b, hits[b].range_m, &mixed, &f, &ring_ranges[b], nullptr);
                row[b] = static_cast<float>(r);
                if (mixed && spread != nullptr) add_spread(j, b, r, f, T_ws);
            }
        }
        if (foliage != nullptr && !foliage_.empty()) {
            for (std::size_t b = 0; b < beams; ++b) {
                const double limit = std::isfinite(row[b]) ? row[b] : reach_m_;
                for (const recording::SceneFoliage& f : foliage_) {
                    double t_in = 0.0, t_out = 0.0;
                    if (!Slab(o, dirs[b], f.min, f.max, t_in, t_out) || t_in >= limit) continue;
                    foliage->push_back({static_cast<std::uint32_t>(j * beams + b),
                                        static_cast<float>(t_in),
                                        static_cast<float>(std::min(t_out, limit)),
                                        static_cast<float>(f.hit_per_m)});
                }
            }
        }
    }
}

void ScanGeometry::PoseSensitivity(const GeometryParams& params,
                                   std::span<const std::uint32_t> scans, double sd_m, double sd_rad,
                                   std::vector<float>& out, std::vector<float>& edge_alt_m,
                                   std::vector<float>& edge_share) const {
    const auto beams = static_cast<std::size_t>(beams_);
    out.assign(scans.size() * beams, 0.0f);
    edge_alt_m.assign(scans.size() * beams, std::numeric_limits<float>::quiet_NaN());
    edge_share.assign(scans.size() * beams, 0.0f);
    std::vector<PoseSpread> moves(beams);
    Eigen::Isometry3d T_cs = sensor_.mount.Transform();
    T_cs.linear() = T_cs.linear() * RotationFromRpy(params.roll, params.pitch, params.yaw);
    const double first = sensor_.BeamAngleDeg(0) * M_PI / 180.0,
                 step = sensor_.res_deg * M_PI / 180.0;
    std::vector<Eigen::Vector3d> dirs(beams);
    std::vector<sensor::SurfaceHit> centre(beams), moved(beams);
    std::mt19937_64 unused(1);
    auto cast = [&](const Pose& carriage, std::vector<sensor::SurfaceHit>& hits) {
        const Eigen::Isometry3d T_ws = carriage.Transform() * T_cs;
        const Eigen::Matrix3d R = T_ws.linear();
        for (std::size_t b = 0; b < beams; ++b) dirs[b] = R * beam_dirs_s_[b];
        caster_.CastFan(sensor::BeamFan{T_ws.translation(), R, first, step, dirs}, reach_m_, unused,
                        hits);
    };
    for (std::size_t j = 0; j < scans.size(); ++j) {
        const Pose carriage = CarriageAt(scans[j], params.latency_s);
        cast(carriage, centre);
        std::fill(moves.begin(), moves.end(), PoseSpread{});
        for (int k = 0; k < 2 * kAxisCount; ++k) {
            Pose p = carriage;
            p.values[k / 2] += (k % 2 ? -1.0 : 1.0) * (k / 2 < 3 ? sd_m : sd_rad);
            cast(p, moved);
            for (std::size_t b = 0; b < beams; ++b)
                moves[b].Add(centre[b].range_m, moved[b].range_m);
        }
        for (std::size_t b = 0; b < beams; ++b) {
            out[j * beams + b] = moves[b].Sd();
            edge_alt_m[j * beams + b] = static_cast<float>(moves[b].alt_m);
            edge_share[j * beams + b] = moves[b].Share();
        }
    }
}

}  // namespace sistr::diagnose
