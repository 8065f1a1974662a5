#pragma once
// The planar initial guess: before the local alternation of eq. 5, each consecutive scan pair's
// motion is searched globally in yaw. Eq. 5's alternation is local: nearest neighbours from a
// pose some tens of degrees off (wheel odometry in a turn) pull towards a wrong minimum, and
// eq. 3's truncation then keeps it there. So for each pair, 2-D point-to-point ICP is started
// from the measured motion turned by every yaw offset within +-search_rad; the best results are
// refined by Gauss-Newton on that pair's eq. 2 + eq. 3 (point-to-line under B), and the lowest
// wins. The winners, chained, are the poses the alternation starts from; the measurements y_t
// in eqs. 1-2 are not changed.
#include <Eigen/Core>
#include <vector>

#include "scan_association.hpp"

namespace sistr::mapping {

// Motion of the current carriage in the previous carriage's frame, in the plane.
struct PlanarMotion {
    double x = 0.0;
    double y = 0.0;
    double yaw = 0.0;
};

struct PairSearchSettings {
    double search_rad = 0.6;  // yaw offsets tried: 0, +-step, ... up to +-search_rad
    double step_rad = 0.1;
    double point_sd_m = 0.1;         // the ICP's last gate is sqrt(alpha) point_sd_m
    double point_normal_sd_m = 0.0;  // B across the surface (point_information.hpp)
    double alpha = 9.0;              // eq. 3's alpha and stride (and B, per point) score the result
    int point_stride = 1;
    double differential_sd_m = 0.05;  // eq. 2's D scores the departure from the measured motion
    double differential_sd_rad = 0.03;
};

// previous_points_s and previous_points_c: the previous scan's returns in its sensor and
// carriage frames (indexed as its tree), previous_information their B^-1; current_points_c the
// current scan's returns in its carriage frame. Requires a level mount (planar mapping).
PlanarMotion SearchPairMotion(const ScanTree& previous_tree,
                              const std::vector<Eigen::Vector2d>& previous_points_s,
                              const std::vector<Eigen::Vector3d>& previous_points_c,
                              const std::vector<Eigen::Matrix2d>& previous_information,
                              const std::vector<Eigen::Vector3d>& current_points_c,
                              const PlanarMotion& measured, const MountGeometry& mount,
                              const PairSearchSettings& settings);

// How well the current scan's returns fit the previous scan's at motion m: eq. 3 of the pair
// (without the 1/2) over every settings.point_stride-th current point, and the share of those
// points below alpha. Same arguments as SearchPairMotion.
struct PairFit {
    double nll = 0.0;
    double inlier_share = 0.0;
};
PairFit ScorePairMotion(const ScanTree& previous_tree,
                        const std::vector<Eigen::Vector2d>& previous_points_s,
                        const std::vector<Eigen::Vector3d>& previous_points_c,
                        const std::vector<Eigen::Matrix2d>& previous_information,
                        const std::vector<Eigen::Vector3d>& current_points_c, const PlanarMotion& m,
                        const MountGeometry& mount, const PairSearchSettings& settings);

}  // namespace sistr::mapping
