#pragma once
// How good a map is, for tests, `sistr map`'s evaluation block and `sistr map-eval`; never used
// by the mapper itself. Pose error against reference poses; map error as the distance of map
// points to the true scene surfaces (the scene is read here only); the relation metric of
// Kuemmerle et al. 2009 ("On measuring the accuracy of SLAM algorithms", Auton. Robots 27(4)).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <vector>

#include "sistr/core/pose.hpp"
#include "sistr/recording/scene.hpp"

namespace sistr::mapping {

struct PoseError {
    double rms_translation_m = 0.0;  // sqrt(mean |p - p_ref|^2)
    double rms_xyz_m[3] = {0.0, 0.0, 0.0};
    double rms_rotation_rad = 0.0;  // angle of R_ref^T R
};
PoseError ComparePoses(const std::vector<Pose>& estimate, const std::vector<Pose>& reference);

// Distance (m) from p to the nearest surface of the scene: floor plane, boxes, cylinders,
// wires; 0 inside a foliage volume (foliage has no surface: a hit may be anywhere inside).
double DistanceToScene(const recording::Scene& scene, const Eigen::Vector3d& p_w);

struct MapError {
    std::size_t points = 0;
    double rms_m = 0.0;
    double p95_m = 0.0;
    double mean_m = 0.0;
};
MapError CompareToScene(const std::vector<Eigen::Vector3d>& points_w,
                        const recording::Scene& scene);

// Map sharpness: how many cells of a regular grid (cell_m; x-y for a planar map, x-y-z for a
// 6-DOF one) hold at least one point. A map whose scans are placed consistently draws each
// surface once, a doubled wall twice: fewer cells is crisper. Needs no reference.
std::size_t OccupiedCells(const std::vector<Eigen::Vector3d>& points_w, double cell_m, bool planar);

// A relation (t1, t2, reference motion from the pose at t1 to the pose at t2, in the frame of
// the pose at t1): one line `t1 t2 x y z roll pitch yaw` of a .relations file.
struct Relation {
    double t1 = 0.0;
    double t2 = 0.0;
    Pose motion;
};

// Reads a .relations file (8 numbers per line, '#' comments); errors name file and line.
std::vector<Relation> ReadRelations(const std::filesystem::path& file);
// Relations from reference poses at scan times t: every pair of scans one step apart
// (max_dt_s <= 0), or every pair with 0 < t2 - t1 <= max_dt_s.
std::vector<Relation> RelationsFromPoses(const std::vector<double>& t,
                                         const std::vector<Pose>& reference, double max_dt_s);

// Relations between scans i < j with min_dt_s < t_j - t_i <= max_dt_s (max_dt_s infinite: the
// whole run): every such pair when there are at most `count`, else `count` pairs drawn uniformly
// without replacement by a generator seeded with `seed` (the same sample every run), in time
// order. The span-wise figures of `sistr map-eval` (up to 100 s, the whole run).
std::vector<Relation> SampledRelations(const std::vector<double>& t,
                                       const std::vector<Pose>& reference, double min_dt_s,
                                       double max_dt_s, std::size_t count, std::uint64_t seed);

struct RelationError {
    std::size_t relations = 0;
    double abs_trans_mean_m = 0.0, abs_trans_sd_m = 0.0;
    double sq_trans_mean_m2 = 0.0, sq_trans_sd_m2 = 0.0;
    double abs_rot_mean_deg = 0.0, abs_rot_sd_deg = 0.0;
    double sq_rot_mean_deg2 = 0.0, sq_rot_sd_deg2 = 0.0;
    double abs_trans_max_m = 0.0;
};
// Error of each relation: the estimated motion (x_1^-1 x_2) composed with the inverse reference
// motion; its translation norm and rotation angle, as mean and standard deviation. The estimate's
// pose at each relation time is the one whose time is within tolerance_s; a relation time with
// none is an error naming it.
RelationError EvaluateRelations(const std::vector<Relation>& relations,
                                const std::vector<double>& t, const std::vector<Pose>& estimate,
                                double tolerance_s = 1e-3);

}  // namespace sistr::mapping
