#include "link_motion.hpp"

#include <cmath>

#include "pose_math.hpp"
#include "sistr/core/error.hpp"

namespace sistr::mapping {
namespace {

// Seeds closer than this to an earlier one start the same search.
constexpr double kSameSeedM = 0.05;
constexpr double kSameSeedRad = 0.02;

bool Near(const PlanarMotion& a, const PlanarMotion& b) {
    return std::hypot(a.x - b.x, a.y - b.y) < kSameSeedM &&
           std::abs(WrapAngle(a.yaw - b.yaw)) < kSameSeedRad;
}

}  // namespace

LinkMotion SearchLinkMotion(const ScanTree& tree_a, const std::vector<Eigen::Vector2d>& points_s_a,
                            const std::vector<Eigen::Vector3d>& points_c_a,
                            const std::vector<Eigen::Matrix2d>& information_a,
                            const std::vector<Eigen::Vector3d>& points_c_b,
                            const std::vector<PlanarMotion>& seeds, double enough_share,
                            const MountGeometry& mount, const PairSearchSettings& settings) {
    if (seeds.empty()) throw Error("SearchLinkMotion: no seed");
    LinkMotion best;
    bool found = false;
    for (std::size_t k = 0; k < seeds.size(); ++k) {
        bool searched = false;
        for (std::size_t e = 0; e < k && !searched; ++e) searched = Near(seeds[k], seeds[e]);
        if (searched) continue;
        LinkMotion candidate;
        candidate.motion = SearchPairMotion(tree_a, points_s_a, points_c_a, information_a,
                                            points_c_b, seeds[k], mount, settings);
        candidate.fit = ScorePairMotion(tree_a, points_s_a, points_c_a, information_a, points_c_b,
                                        candidate.motion, mount, settings);
        if (!found || candidate.fit.nll < best.fit.nll) best = candidate;
        found = true;
        if (best.fit.inlier_share >= enough_share) break;
    }
    return best;
}

}  // namespace sistr::mapping
