#pragma once
// A planar link's relative motion (MappingLinks::kConsistent): where a return to an area lies
// against the earlier visit. The consecutive alignment's poses can be off there by the drift of
// a whole loop (small yaw errors of many steps add up) and the odometry by its own, so the motion
// is searched from both (pair_search.hpp: ICP over a range of yaw starts, refined on the pair's
// eq. 3) and the better fit kept. How well it fits (the share of inliers) says whether the two
// scans see the same surfaces at all.
#include <Eigen/Core>
#include <vector>

#include "pair_search.hpp"

namespace sistr::mapping {

struct LinkMotion {
    PlanarMotion motion;  // of b's carriage in a's
    PairFit fit;          // eq. 3 of the pair there, every point
};

// Scan a as SearchPairMotion's previous scan, b as its current one; seeds: the motions to start
// from, in order (the search's measured motion; a seed within a few centimetres and a degree of
// one before it is not searched again, and none after a search whose fit reaches `enough_share`
// of inliers). settings' eq. 2 sd should be wide: a seed is no measurement of the link. Requires
// at least one seed.
LinkMotion SearchLinkMotion(const ScanTree& tree_a, const std::vector<Eigen::Vector2d>& points_s_a,
                            const std::vector<Eigen::Vector3d>& points_c_a,
                            const std::vector<Eigen::Matrix2d>& information_a,
                            const std::vector<Eigen::Vector3d>& points_c_b,
                            const std::vector<PlanarMotion>& seeds, double enough_share,
                            const MountGeometry& mount, const PairSearchSettings& settings);

}  // namespace sistr::mapping
