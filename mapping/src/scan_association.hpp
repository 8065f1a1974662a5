#pragma once
// Eq. 3's inner minimisation: for every point of the current scan, its nearest point of the
// previous scan, by a 2-D k-d tree (nanoflann) over the previous scan's returns in its own
// sensor frame. The trees are built once per scan: the search maps the current point into the
// previous frame rather than the previous scan into the current one.
#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <nanoflann.hpp>
#include <vector>

#include "scan_consistency_cost.hpp"
#include "sistr/core/pose.hpp"

namespace sistr::mapping {

class ScanTree {
  public:
    explicit ScanTree(const std::vector<Eigen::Vector2d>& points_s);
    ScanTree(const ScanTree&) = delete;
    ScanTree& operator=(const ScanTree&) = delete;

    static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

    // Index and squared distance (m^2) of the nearest point to q_s.
    std::size_t Nearest(const Eigen::Vector2d& q_s, double& squared_distance) const;
    // The same, but kNone when no point is closer than sqrt(max_squared_distance): the search
    // then prunes every branch farther than that, several times faster for the far points that
    // eq. 3 truncates and the ICP's gate drops anyway.
    std::size_t NearestWithin(const Eigen::Vector2d& q_s, double max_squared_distance,
                              double& squared_distance) const;
    // The same from a guess (an index, or kNone): the answer to an earlier query near this one.
    // Its distance bounds the search; the answer is the plain search's (on an exact tie, the
    // guess). In a scan in beam order (InBeamOrder) the search walks out from the guess along
    // the scan instead of descending the tree: a few points instead of a tree's worth of boxes.
    std::size_t NearestWithin(const Eigen::Vector2d& q_s, double max_squared_distance,
                              std::size_t guess, double& squared_distance) const;
    // Whether the points' bearings rise strictly with their index and span at most half a turn
    // (a scanner's returns in beam order, as the mapper builds them): what the walk needs.
    bool InBeamOrder() const { return in_beam_order_; }

    // nanoflann's dataset interface.
    std::size_t kdtree_get_point_count() const { return points_.size(); }
    double kdtree_get_pt(std::size_t index, std::size_t dim) const { return points_[index][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
        return false;
    }

  private:
    std::size_t NearestAlongScan(const Eigen::Vector2d& q_s, std::size_t guess,
                                 double guess_squared, double& squared_distance) const;

    using Index =
        nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, ScanTree>,
                                            ScanTree, 2, std::size_t>;
    const std::vector<Eigen::Vector2d>& points_;
    std::vector<Eigen::Vector2d> directions_;  // unit bearing of each point (beam order only)
    bool in_beam_order_ = false;
    std::unique_ptr<Index> index_;
};

struct PairAssociation {
    std::vector<PointPair> inliers;  // squared Mahalanobis distance below alpha
    std::size_t outliers = 0;
    double nll_scans = 0.0;  // sum_i min[alpha, d_i^T B^-1 d_i] (eq. 3, without the 1/2)
};

// The mount as the association and eq. 3 use it.
struct MountGeometry {
    Eigen::Matrix3d R_carriage_sensor;
    Eigen::Vector3d t_carriage_sensor;
};

// Associates every point_stride-th point of the current scan (points_current_c: carriage frame)
// with the previous scan's tree, at the poses given. The nearest point is Euclidean; its B
// (previous_information, point_information.hpp) scores the distance. largest_variance_m2 bounds
// every B (LargestPointVariance): a point farther than sqrt(alpha * it) from all previous points
// is truncated whichever is nearest, so the search looks no farther. `guesses` (one per current
// point, kNone or an earlier alternation's nearest point) start the searches and are updated.
PairAssociation AssociatePair(const ScanTree& previous_tree,
                              const std::vector<Eigen::Vector2d>& previous_points_s,
                              const std::vector<Eigen::Matrix2d>& previous_information,
                              const std::vector<Eigen::Vector3d>& points_current_c,
                              const Pose& pose_previous, const Pose& pose_current,
                              const MountGeometry& mount, double alpha, double largest_variance_m2,
                              int point_stride, std::vector<std::size_t>& guesses);

}  // namespace sistr::mapping
