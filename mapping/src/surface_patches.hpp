#pragma once
// Surfaces that many scans see: the map at the current poses cut into voxels that stay whole
// where their returns lie on one plane (a floor, a wall, a box's top) and split, down to a least
// size, where they do not (an edge, a corner), as in BALM's adaptive voxels (Liu and Zhang 2021).
// Each plane found becomes a landmark shared by every scan that sees it (patch_plane_cost.hpp):
// eq. 3 compares a pair of scans in one scan's plane, so a wander common to the neighbouring
// scans stays invisible to it, where the floor under a pass and under the pass a minute later
// is one plane.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "sistr/core/pose.hpp"

namespace sistr::mapping {

// One scan's returns on one patch, reduced to what a plane's squared distances need: the sum
// over the points of (n . (R q + t) - d)^2 is N [(n . (R c + t) - d)^2 + sum_k l_k (n . R u_k)^2]
// with c their centroid and (l_k, u_k) their covariance's eigenpairs, in the carriage frame.
struct PatchObservation {
    std::size_t scan = 0;
    double points = 0.0;
    Eigen::Vector3d centroid_c;
    std::array<double, 3> variances{};      // l_k, m^2
    std::array<Eigen::Vector3d, 3> axes{};  // u_k
};

struct SurfacePatch {
    Eigen::Vector3d normal;  // unit, in W
    double offset = 0.0;     // n . p = offset on the plane, m
    double rms_m = 0.0;      // the points' distance from it when found
    double size_m = 0.0;     // its voxel's edge (the largest, merged)
    std::size_t voxels = 1;  // voxels merged into it
    std::vector<PatchObservation> observations;
};

struct SurfacePatchSettings {
    double root_m = 2.0;         // the largest voxel's edge
    double least_m = 0.25;       // no voxel is split below this
    double planar_rms_m = 0.02;  // a plane: its points within this rms of it
    double planar_max_m = 0.06;  // and within this of it, but for planar_outlier_share of them
    double planar_outlier_share = 0.002;
    int min_scan_points = 5;  // a scan's share of a patch: fewer points are left out
    double min_span_s = 5.0;  // a patch seen over less time adds nothing eq. 3 lacks
    // Patches whose union is still a plane (its rms within planar_rms_m, normals within
    // merge_angle_rad, each centroid within planar_rms_m of the union's plane) become one: a floor
    // is one floor on either side of a box, and a wall one wall along the whole room, where
    // voxel-sized planes could each tilt with a wander that follows position.
    double merge_angle_rad = 0.05;
};

// points_c: each scan's returns in its carriage frame; poses: the carriage in W per scan.
std::vector<SurfacePatch> FindSurfacePatches(
    const std::vector<std::vector<Eigen::Vector3d>>& points_c, const std::vector<double>& t,
    const std::vector<Pose>& poses, const SurfacePatchSettings& settings);

}  // namespace sistr::mapping
