#pragma once
// Eq. 3's B per point of a scan, as its inverse (the information matrix) in the scan plane.
// Isotropic, B = sd^2 I, unless a normal sd is given: then B is sd_normal^2 across the surface
// the point lies on and sd^2 along it (B = sd_n^2 n n^T + sd^2 t t^T), where the surface is a
// line fitted through the point's neighbours in beam order. A current point's distance to its
// nearest previous point then counts mostly across the wall: a wall sampled at other bearings
// (the next scan, turned) does not pull the pose along itself, which point-to-point does.
#include <Eigen/Core>
#include <vector>

namespace sistr::mapping {

// One matrix per point of points_s (a scan's returns in beam order, sensor frame), m^-2.
// normal_sd_m <= 0: isotropic for all. Points without a line-like neighbourhood stay isotropic.
std::vector<Eigen::Matrix2d> PointInformation(const std::vector<Eigen::Vector2d>& points_s,
                                              double sd_m, double normal_sd_m);

// The largest variance (m^2) in any direction of any B that PointInformation gives for these sds.
double LargestPointVariance(double sd_m, double normal_sd_m);

}  // namespace sistr::mapping
