#include "sistr/sensor/scene_caster.hpp"

#include <algorithm>
#include <cmath>

#include "sistr/sensor/material_table.hpp"
#include "sistr/sensor/measurement_model_noise.hpp"

namespace sistr::sensor {
namespace {

// Bounding boxes grow by this much so that rounding in the culling never drops a grazing beam;
// the exact primitive tests decide.
constexpr double kBoundPadM = 1e-6;
constexpr double kAngleMarginRad = 1e-9;

Eigen::Vector3d Inverse(const Eigen::Vector3d& d) { return d.cwiseInverse(); }

// A solid lies inside its bound, so a ray that misses the bound, or enters it no nearer than
// `best_m`, cannot hit it nearer: one slab test instead of a cylinder's or a capsule's.
template <class Bound>
bool MayHitBefore(const Bound& b, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                  const Eigen::Vector3d& inv_direction, double best_m) {
    const RayInterval box = RayBox(origin, direction, inv_direction, b.min, b.max);
    return !box.Empty() && box.t_out > kRayEpsilonM && box.t_in < best_m;
}

double WrapPi(double angle_rad) {
    if (angle_rad > M_PI) return angle_rad - 2.0 * M_PI;
    if (angle_rad <= -M_PI) return angle_rad + 2.0 * M_PI;
    return angle_rad;
}

}  // namespace

SceneCaster::SceneCaster(const recording::Scene& scene) : floor_z_(scene.floor_z) {
    const auto add_bound = [this](const Eigen::Vector3d& min, const Eigen::Vector3d& max, Kind kind,
                                  std::size_t index) {
        bounds_.push_back({min.array() - kBoundPadM, max.array() + kBoundPadM, kind,
                           static_cast<std::uint32_t>(index)});
    };
    for (const recording::SceneBox& b : scene.boxes) {
        boxes_.push_back({b.min, b.max, MaterialReflectivity(b.material)});
        add_bound(b.min, b.max, Kind::kBox, boxes_.size() - 1);
    }
    for (const recording::SceneCylinder& c : scene.cylinders) {
        cylinders_.push_back({c.base.x(), c.base.y(), c.radius, c.base.z(), c.base.z() + c.height,
                              MaterialReflectivity(c.material)});
        const Eigen::Vector3d r(c.radius, c.radius, 0.0);
        add_bound(c.base - r, c.base + r + Eigen::Vector3d(0.0, 0.0, c.height), Kind::kCylinder,
                  cylinders_.size() - 1);
    }
    for (const recording::SceneWire& w : scene.wires) {
        const double length = (w.b - w.a).norm();
        wires_.push_back({w.a, (w.b - w.a) / length, length, w.radius});
        const Eigen::Vector3d r = Eigen::Vector3d::Constant(w.radius);
        add_bound(w.a.cwiseMin(w.b) - r, w.a.cwiseMax(w.b) + r, Kind::kWire, wires_.size() - 1);
    }
    for (const recording::SceneFoliage& f : scene.foliage) {
        foliage_.push_back({f.min, f.max, f.hit_per_m});
        add_bound(f.min, f.max, Kind::kFoliage, foliage_.size() - 1);
    }
}

double SceneCaster::SolidCrossing(Kind kind, std::uint32_t index, const Eigen::Vector3d& origin,
                                  const Eigen::Vector3d& direction,
                                  const Eigen::Vector3d& inv_direction) const {
    switch (kind) {
        case Kind::kBox: {
            const Box& b = boxes_[index];
            return FirstCrossing(RayBox(origin, direction, inv_direction, b.min, b.max));
        }
        case Kind::kCylinder: {
            const Cylinder& c = cylinders_[index];
            return FirstCrossing(RayVerticalCylinder(origin, direction, c.center_x, c.center_y,
                                                     c.radius_m, c.z_bottom, c.z_top));
        }
        case Kind::kWire: {
            const Wire& w = wires_[index];
            return FirstCrossing(
                RayCapsule(origin, direction, w.a, w.axis, w.length_m, w.radius_m));
        }
        case Kind::kFoliage:
            break;
    }
    return kNoHit;
}

double SceneCaster::SolidReflectivity(Kind kind, std::uint32_t index) const {
    switch (kind) {
        case Kind::kBox:
            return boxes_[index].reflectivity;
        case Kind::kCylinder:
            return cylinders_[index].reflectivity;
        case Kind::kWire:
            return kWireReflectivity;
        case Kind::kFoliage:
            break;
    }
    return kFoliageReflectivity;
}

void SceneCaster::Consider(const Bound& b, const Eigen::Vector3d& origin,
                           const Eigen::Vector3d& direction, const Eigen::Vector3d& inv,
                           std::mt19937_64& rng, SurfaceHit& best) const {
    if (b.kind == Kind::kFoliage) {
        const Foliage& f = foliage_[b.index];
        const RayInterval volume = RayBox(origin, direction, inv, f.min, f.max);
        if (volume.Empty() || std::max(volume.t_in, 0.0) >= best.range_m) return;
        const double t = FoliageHit(volume, ExponentialDraw(rng, f.hit_per_m));
        if (t < best.range_m) best = {t, kFoliageReflectivity};
        return;
    }
    if (b.kind != Kind::kBox && !MayHitBefore(b, origin, direction, inv, best.range_m)) return;
    const double t = SolidCrossing(b.kind, b.index, origin, direction, inv);
    if (t < best.range_m) best = {t, SolidReflectivity(b.kind, b.index)};
}

SurfaceHit SceneCaster::Cast(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& direction_w,
                             double max_range_m, std::mt19937_64& rng) const {
    const Eigen::Vector3d inv = Inverse(direction_w);
    SurfaceHit best{RayFloor(origin_w, direction_w, floor_z_), kFloorReflectivity};
    for (const Bound& b : bounds_) Consider(b, origin_w, direction_w, inv, rng, best);
    if (best.range_m > max_range_m) best = {};
    return best;
}

SurfaceHit SceneCaster::CastAmong(std::span<const std::uint32_t> candidates,
                                  const Eigen::Vector3d& origin_w,
                                  const Eigen::Vector3d& direction_w, double max_range_m,
                                  std::mt19937_64& rng) const {
    const Eigen::Vector3d inv = Inverse(direction_w);
    SurfaceHit best{RayFloor(origin_w, direction_w, floor_z_), kFloorReflectivity};
    for (const std::uint32_t i : candidates)
        Consider(bounds_[i], origin_w, direction_w, inv, rng, best);
    if (best.range_m > max_range_m) best = {};
    return best;
}

void SceneCaster::BundleCandidates(const RayBundle& bundle, double max_range_m,
                                   std::vector<std::uint32_t>& out) const {
    const Eigen::Vector3d& o = bundle.origin_w;
    const Eigen::Vector3d& d = bundle.direction_w;
    // A ray of the bundle has |d' - d| <= angle and d'_z <= d_z + angle; one starting at least
    // kRayEpsilonM above the floor and going down meets it by (o_z + radius - floor) / -d'_z,
    // and nothing beyond that distance (or the range limit) can be its answer.
    const double angle = bundle.half_angle_rad;
    double reach = max_range_m;
    if (o.z() - bundle.origin_radius_m - floor_z_ > kRayEpsilonM && d.z() + angle < 0.0) {
        reach = std::min(reach, (o.z() + bundle.origin_radius_m - floor_z_) / -(d.z() + angle));
    }
    // Where such a ray is at distance t <= reach it is within radius + t angle of the axis'
    // point at t: a solid it meets by then has its bound, grown by that much, on the axis.
    const double grow = bundle.origin_radius_m + reach * angle + kBoundPadM;
    const Eigen::Vector3d inv = Inverse(d);
    out.clear();
    for (std::size_t i = 0; i < bounds_.size(); ++i) {
        const Bound& b = bounds_[i];
        if (b.kind != Kind::kFoliage) {
            const RayInterval near =
                RayBox(o, d, inv, (b.min.array() - grow).matrix(), (b.max.array() + grow).matrix());
            if (near.Empty() || near.t_out < 0.0 || near.t_in > reach) continue;
        }
        out.push_back(static_cast<std::uint32_t>(i));
    }
}

bool SceneCaster::BeamSpan(const BeamFan& fan, const Bound& bound, double max_range_m, int& first,
                           int& last) const {
    const Eigen::Vector3d& o = fan.origin_w;
    const Eigen::Vector3d closest = o.cwiseMax(bound.min).cwiseMin(bound.max);
    const double reach2 = (closest - o).squaredNorm();
    if (reach2 > max_range_m * max_range_m) return false;
    const int n = static_cast<int>(fan.directions_w.size());
    first = 0;
    last = n - 1;
    if (reach2 == 0.0) return true;  // the origin is inside the bound: every beam may hit

    const Eigen::Vector3d normal = fan.R_world_sensor.col(2);
    const Eigen::Vector3d center = 0.5 * (bound.min + bound.max);
    const Eigen::Vector3d half = 0.5 * (bound.max - bound.min);
    // The bound's nearest distance from the scan plane (> 0: all on one side of it).
    const double off_plane = std::fabs(normal.dot(center - o)) - normal.cwiseAbs().dot(half);
    if (off_plane > 0.0) {
        if (fan.spread_rad <= 0.0) return false;
        // A ray within spread_rad of the plane is at most t sin(spread) off it at distance t, and
        // reaches the bound no farther than its farthest corner or the range limit.
        const double farthest = std::min(max_range_m, (center - o).norm() + half.norm());
        if (off_plane > std::sin(fan.spread_rad) * farthest + kBoundPadM) return false;
    }

    // The fan covers angles in [0, pi] of S for any LMS200 variant; wider fans are not culled.
    const double fan_last = fan.first_angle_rad + (n - 1) * fan.step_rad;
    if (fan.first_angle_rad < -kAngleMarginRad || fan_last > M_PI + kAngleMarginRad) return true;

    const Eigen::Vector3d ex = fan.R_world_sensor.col(0);
    const Eigen::Vector3d ey = fan.R_world_sensor.col(1);
    const auto angle = [&](const Eigen::Vector3d& p) {
        const Eigen::Vector3d v = p - o;
        return std::atan2(ex.dot(v), -ey.dot(v));  // phi of recording format section 1
    };
    const double phi_center = angle(center);
    double lo = kNoHit;
    double hi = -kNoHit;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d p((corner & 1) ? bound.max.x() : bound.min.x(),
                                (corner & 2) ? bound.max.y() : bound.min.y(),
                                (corner & 4) ? bound.max.z() : bound.min.z());
        const double d = WrapPi(angle(p) - phi_center);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
    }
    // Corners not within a half-plane of the fan's plane: the bound surrounds the origin.
    if (hi - lo >= M_PI - 1e-6) return true;
    // A ray within spread_rad of beam i's direction projects onto the plane within spread_rad of
    // its angle (cos spread <= cos elevation cos azimuth difference <= cos azimuth difference).
    lo += phi_center - kAngleMarginRad - fan.spread_rad;
    hi += phi_center + kAngleMarginRad + fan.spread_rad;
    // [lo, hi] is shorter than pi and the fan lies in [0, pi]: at most one 2 pi turn of the
    // interval meets the fan, and an interval wholly below 0 meets it one turn up.
    if (hi < 0.0) {
        lo += 2.0 * M_PI;
        hi += 2.0 * M_PI;
    }
    first = std::max(0, static_cast<int>(std::ceil((lo - fan.first_angle_rad) / fan.step_rad)));
    last = std::min(n - 1, static_cast<int>(std::floor((hi - fan.first_angle_rad) / fan.step_rad)));
    return first <= last;
}

void SceneCaster::CastFan(const BeamFan& fan, double max_range_m, std::mt19937_64& rng,
                          std::span<SurfaceHit> hits) const {
    const std::span<const Eigen::Vector3d> dirs = fan.directions_w;
    const Eigen::Vector3d& o = fan.origin_w;
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        hits[i] = {RayFloor(o, dirs[i], floor_z_), kFloorReflectivity};
    }
    for (const Bound& b : bounds_) {
        int first = 0;
        int last = 0;
        if (!BeamSpan(fan, b, max_range_m, first, last)) continue;
        if (b.kind == Kind::kFoliage) {
            const Foliage& f = foliage_[b.index];
            for (int i = first; i <= last; ++i) {
                const Eigen::Vector3d& d = dirs[i];
                const RayInterval volume = RayBox(o, d, Inverse(d), f.min, f.max);
                if (volume.Empty() || std::max(volume.t_in, 0.0) >= hits[i].range_m) continue;
                const double t = FoliageHit(volume, ExponentialDraw(rng, f.hit_per_m));
                if (t < hits[i].range_m) hits[i] = {t, kFoliageReflectivity};
            }
            continue;
        }
        const double reflectivity = SolidReflectivity(b.kind, b.index);
        for (int i = first; i <= last; ++i) {
            const Eigen::Vector3d& d = dirs[i];
            const Eigen::Vector3d inv = Inverse(d);
            if (b.kind != Kind::kBox && !MayHitBefore(b, o, d, inv, hits[i].range_m)) continue;
            const double t = SolidCrossing(b.kind, b.index, o, d, inv);
            if (t < hits[i].range_m) hits[i] = {t, reflectivity};
        }
    }
    for (std::size_t i = 0; i < dirs.size(); ++i) {
        if (hits[i].range_m > max_range_m) hits[i] = {};
    }
}

}  // namespace sistr::sensor
