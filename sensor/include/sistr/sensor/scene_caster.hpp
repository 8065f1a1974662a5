#pragma once
// The first surface along a ray through a scene (recording format, section 4), world frame W,
// metres: the floor plane, boxes, vertical cylinders, wires (capsules) and foliage (a Poisson
// process of hits inside a volume). Primitive semantics are those of ray_primitives.hpp.
//
// CastFan casts all beams of one scan at once. The beams share an origin and lie in the sensor's
// x-y plane (or within a small angle of it), so a primitive can be hit only by the beams whose
// angles span its bounding box as seen within that plane: each primitive is culled once per scan
// (box-plane test, then the angular interval of its box's corners) and then tested against its
// few beams only.
#include <Eigen/Core>
#include <cstdint>
#include <random>
#include <span>
#include <vector>

#include "sistr/recording/scene.hpp"
#include "sistr/sensor/ray_primitives.hpp"

namespace sistr::sensor {

struct SurfaceHit {
    double range_m = kNoHit;    // distance along the unit direction; kNoHit: none within reach
    double reflectivity = 0.0;  // diffuse reflectivity of the surface hit, [0, 1]
};

// One scan's beams: origin and orientation of the sensor S in W, and the beam directions in W.
// Beam i must have the angle first_angle_rad + i * step_rad in S (recording format, section 1:
// direction (sin phi, -cos phi, 0) in S), or lie within spread_rad of that direction: one ray of
// each beam's footprint, off the scan plane. The culling widens by spread_rad, so the answers stay
// Cast's.
struct BeamFan {
    Eigen::Vector3d origin_w = Eigen::Vector3d::Zero();
    Eigen::Matrix3d R_world_sensor = Eigen::Matrix3d::Identity();
    double first_angle_rad = 0.0;
    double step_rad = 0.0;
    std::span<const Eigen::Vector3d> directions_w;  // unit vectors
    double spread_rad = 0.0;                        // small: a beam's divergence, not degrees
};

// A narrow bundle of rays: origins within origin_radius_m of origin_w, unit directions within
// half_angle_rad of direction_w (a unit vector). A beam's footprint under small pose changes.
struct RayBundle {
    Eigen::Vector3d origin_w = Eigen::Vector3d::Zero();
    Eigen::Vector3d direction_w = Eigen::Vector3d::UnitX();
    double origin_radius_m = 0.0;
    double half_angle_rad = 0.0;
};

class SceneCaster {
  public:
    explicit SceneCaster(const recording::Scene& scene);

    // The first surface along origin + t * direction (direction a unit vector) with
    // kRayEpsilonM < t <= max_range_m; foliage draws its hit distance from rng.
    SurfaceHit Cast(const Eigen::Vector3d& origin_w, const Eigen::Vector3d& direction_w,
                    double max_range_m, std::mt19937_64& rng) const;

    // Cast for every beam of the fan into hits (size fan.directions_w.size()). The answers equal
    // Cast's beam by beam; only the order of the foliage draws differs.
    void CastFan(const BeamFan& fan, double max_range_m, std::mt19937_64& rng,
                 std::span<SurfaceHit> hits) const;

    // The primitives (indices for CastAmong, in Cast's order) a ray of the bundle may meet
    // before the floor or max_range_m: every foliage volume, and every solid that comes within
    // the bundle's reach of its axis before every ray of it has met the floor. So CastAmong on
    // them gives each ray of the bundle Cast's answer, and the same foliage draws. `out` is
    // replaced (its capacity kept: a diagnosis asks once a straddling beam).
    void BundleCandidates(const RayBundle& bundle, double max_range_m,
                          std::vector<std::uint32_t>& out) const;
    SurfaceHit CastAmong(std::span<const std::uint32_t> candidates, const Eigen::Vector3d& origin_w,
                         const Eigen::Vector3d& direction_w, double max_range_m,
                         std::mt19937_64& rng) const;

    std::size_t PrimitiveCount() const { return bounds_.size(); }

  private:
    enum class Kind : std::uint8_t { kBox, kCylinder, kWire, kFoliage };
    struct Box {
        Eigen::Vector3d min, max;
        double reflectivity;
    };
    struct Cylinder {
        double center_x, center_y, radius_m, z_bottom, z_top, reflectivity;
    };
    struct Wire {
        Eigen::Vector3d a, axis;
        double length_m, radius_m;
    };
    struct Foliage {
        Eigen::Vector3d min, max;
        double hit_per_m;
    };
    struct Bound {  // a primitive's axis-aligned bounding box, solids first, foliage last
        Eigen::Vector3d min, max;
        Kind kind;
        std::uint32_t index;
    };

    // [first, last] beams of the fan that may hit inside `bound`; false when none may.
    bool BeamSpan(const BeamFan& fan, const Bound& bound, double max_range_m, int& first,
                  int& last) const;
    double SolidCrossing(Kind kind, std::uint32_t index, const Eigen::Vector3d& origin,
                         const Eigen::Vector3d& direction,
                         const Eigen::Vector3d& inv_direction) const;
    double SolidReflectivity(Kind kind, std::uint32_t index) const;
    // Cast's step for one primitive: `best` becomes its hit when that is nearer.
    void Consider(const Bound& bound, const Eigen::Vector3d& origin,
                  const Eigen::Vector3d& direction, const Eigen::Vector3d& inv_direction,
                  std::mt19937_64& rng, SurfaceHit& best) const;

    double floor_z_;
    std::vector<Box> boxes_;
    std::vector<Cylinder> cylinders_;
    std::vector<Wire> wires_;
    std::vector<Foliage> foliage_;
    std::vector<Bound> bounds_;
};

}  // namespace sistr::sensor
