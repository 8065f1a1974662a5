#pragma once
// Ray intersections with the scene primitives of the recording format (section 4), world frame W,
// metres. A ray is p(t) = origin + t * direction with a unit direction, so t is a distance.
//
// Every solid primitive (box, vertical finite cylinder, capsule) is convex and closed, so a ray
// meets it in one interval [t_in, t_out] (possibly a single point). The surface the ray crosses
// first is t_in when t_in > kRayEpsilonM, else t_out when t_out > kRayEpsilonM (a sensor inside a
// solid sees its inside wall), else nothing. Because the sets are closed, a ray that only touches
// a box edge, a face it lies in, a cylinder's rim or a capsule tangentially counts as a hit at the
// touching distance.
#include <Eigen/Core>
#include <cmath>
#include <limits>

namespace sistr::sensor {

inline constexpr double kRayEpsilonM = 1e-9;  // surfaces closer than this are behind the ray
inline constexpr double kNoHit = std::numeric_limits<double>::infinity();

struct RayInterval {
    double t_in = kNoHit;
    double t_out = -kNoHit;
    bool Empty() const { return !(t_in <= t_out); }
};

// The first t > kRayEpsilonM at which the ray crosses the boundary of a convex solid whose
// intersection with the ray is `iv`; kNoHit if none.
inline double FirstCrossing(const RayInterval& iv) {
    if (iv.Empty()) return kNoHit;
    if (iv.t_in > kRayEpsilonM) return iv.t_in;
    if (iv.t_out > kRayEpsilonM) return iv.t_out;
    return kNoHit;
}

// Slab test against the axis-aligned box [min, max]. inv_direction = 1 / direction per
// component (infinite where the direction component is 0; those axes are tested by position).
inline RayInterval RayBox(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                          const Eigen::Vector3d& inv_direction, const Eigen::Vector3d& min,
                          const Eigen::Vector3d& max) {
    // Raw arrays: Eigen's element access is a call each in the sanitizer build (-O1).
    const double *o = origin.data(), *d = direction.data(), *inv = inv_direction.data();
    const double *lo = min.data(), *hi = max.data();
    double t_in = -kNoHit;
    double t_out = kNoHit;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0.0) {
            // Parallel to the slab: (min - o) * inf would be NaN on a face; decide by position.
            if (o[k] < lo[k] || o[k] > hi[k]) return {};
            continue;
        }
        double t0 = (lo[k] - o[k]) * inv[k];
        double t1 = (hi[k] - o[k]) * inv[k];
        if (t0 > t1) std::swap(t0, t1);
        t_in = t0 > t_in ? t0 : t_in;
        t_out = t1 < t_out ? t1 : t_out;
    }
    return {t_in, t_out};
}

// The roots of |q + t * v|^2 = r^2 for the 2-D or 3-D parts given as dot products:
// a = v.v, half_b = q.v, c = q.q - r^2. Empty when the ray misses (or a = 0).
inline RayInterval QuadraticInterval(double a, double half_b, double c) {
    if (a <= 0.0) return {};
    const double disc = half_b * half_b - a * c;
    if (disc < 0.0) return {};
    const double s = std::sqrt(disc);
    // Numerically stable pair of roots.
    const double q = half_b > 0.0 ? -(half_b + s) : -(half_b - s);
    if (q == 0.0) return {0.0, 0.0};
    double t0 = q / a;
    double t1 = c / q;
    if (t0 > t1) std::swap(t0, t1);
    return {t0, t1};
}

// Vertical cylinder: axis through (center_x, center_y), z in [z_bottom, z_top], radius r.
// Interval = (infinite cylinder) intersected with (slab z_bottom <= z <= z_top).
inline RayInterval RayVerticalCylinder(const Eigen::Vector3d& origin,
                                       const Eigen::Vector3d& direction, double center_x,
                                       double center_y, double radius_m, double z_bottom,
                                       double z_top) {
    const double qx = origin.x() - center_x;
    const double qy = origin.y() - center_y;
    const double a = direction.x() * direction.x() + direction.y() * direction.y();
    const double c = qx * qx + qy * qy - radius_m * radius_m;
    RayInterval iv;
    if (a == 0.0) {  // vertical ray: inside the disc or not
        if (c > 0.0) return {};
        iv = {-kNoHit, kNoHit};
    } else {
        iv = QuadraticInterval(a, qx * direction.x() + qy * direction.y(), c);
        if (iv.Empty()) return iv;
    }
    if (direction.z() == 0.0) {
        if (origin.z() < z_bottom || origin.z() > z_top) return {};
        return iv;
    }
    double t0 = (z_bottom - origin.z()) / direction.z();
    double t1 = (z_top - origin.z()) / direction.z();
    if (t0 > t1) std::swap(t0, t1);
    return {std::max(iv.t_in, t0), std::min(iv.t_out, t1)};
}

inline RayInterval RaySphere(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                             const Eigen::Vector3d& center, double radius_m) {
    const Eigen::Vector3d q = origin - center;
    return QuadraticInterval(direction.squaredNorm(), q.dot(direction),
                             q.squaredNorm() - radius_m * radius_m);
}

// Capsule: every point within radius_m of the segment a + s * axis, s in [0, length_m]
// (axis a unit vector). Convex, so its interval is the union (hull) of the intervals of the
// finite cylinder around the segment and the two end spheres.
inline RayInterval RayCapsule(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                              const Eigen::Vector3d& a, const Eigen::Vector3d& axis,
                              double length_m, double radius_m) {
    const Eigen::Vector3d q = origin - a;
    const double q_axis = q.dot(axis);
    const double d_axis = direction.dot(axis);
    // Components perpendicular to the axis.
    const Eigen::Vector3d q_perp = q - q_axis * axis;
    const Eigen::Vector3d d_perp = direction - d_axis * axis;
    RayInterval side = QuadraticInterval(d_perp.squaredNorm(), q_perp.dot(d_perp),
                                         q_perp.squaredNorm() - radius_m * radius_m);
    if (!side.Empty() && d_axis != 0.0) {
        double s0 = -q_axis / d_axis;
        double s1 = (length_m - q_axis) / d_axis;
        if (s0 > s1) std::swap(s0, s1);
        side = {std::max(side.t_in, s0), std::min(side.t_out, s1)};
    } else if (!side.Empty() && (q_axis < 0.0 || q_axis > length_m)) {
        side = {};
    }
    RayInterval hull = side;
    for (const RayInterval& cap : {RaySphere(origin, direction, a, radius_m),
                                   RaySphere(origin, direction, a + length_m * axis, radius_m)}) {
        if (cap.Empty()) continue;
        hull.t_in = std::min(hull.t_in, cap.t_in);
        hull.t_out = std::max(hull.t_out, cap.t_out);
    }
    return hull;
}

// The floor, the plane z = floor_z: the first crossing t > kRayEpsilonM, or kNoHit.
inline double RayFloor(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double floor_z) {
    if (direction.z() == 0.0) return kNoHit;
    const double t = (floor_z - origin.z()) / direction.z();
    return t > kRayEpsilonM ? t : kNoHit;
}

// Foliage (a Poisson process of hits with rate hit_per_m inside a box volume): the first hit
// is at `exponential_draw_m` (an Exp(hit_per_m) distance) past where the ray enters the volume
// (or past the origin when it starts inside); kNoHit if that is beyond the exit.
inline double FoliageHit(const RayInterval& volume, double exponential_draw_m) {
    if (volume.Empty() || volume.t_out <= kRayEpsilonM) return kNoHit;
    const double entry = std::max(volume.t_in, 0.0);
    const double t = entry + exponential_draw_m;
    return t < volume.t_out ? t : kNoHit;
}

}  // namespace sistr::sensor
