#include "scan_association.hpp"

#include <cmath>

namespace sistr::mapping {

namespace {

constexpr double kHalfTurnSlack = 1e-9;  // rad: a 180-degree scanner's end beams, rounded
// The walk needs the guess closer than this share of |q| (the wedge then stays narrower than
// a sixth of a turn each side, which its proof below relies on); other queries use the tree.
constexpr double kWalkReachShare2 = 0.25;
// Rounding in q x u must never end a walk early: its bound is widened by this share.
constexpr double kReachSlack = 1e-9;

}  // namespace

ScanTree::ScanTree(const std::vector<Eigen::Vector2d>& points_s)
    : points_(points_s),
      index_(std::make_unique<Index>(2, *this, nanoflann::KDTreeSingleIndexAdaptorParams(10))) {
    index_->buildIndex();
    in_beam_order_ = !points_.empty();
    double first_bearing = 0.0, previous_bearing = 0.0;
    directions_.reserve(points_.size());
    for (std::size_t k = 0; k < points_.size() && in_beam_order_; ++k) {
        const double norm = points_[k].norm();
        const double bearing = std::atan2(points_[k].y(), points_[k].x());
        if (k == 0) first_bearing = bearing;
        in_beam_order_ = norm > 0.0 && std::isfinite(norm) &&
                         (k == 0 || bearing > previous_bearing) &&
                         bearing - first_bearing <= M_PI + kHalfTurnSlack;
        directions_.push_back(points_[k] / norm);
        previous_bearing = bearing;
    }
    if (!in_beam_order_) directions_.clear();
}

std::size_t ScanTree::Nearest(const Eigen::Vector2d& q_s, double& squared_distance) const {
    std::size_t index = 0;
    const double query[2] = {q_s.x(), q_s.y()};
    index_->knnSearch(query, 1, &index, &squared_distance);
    return index;
}

std::size_t ScanTree::NearestWithin(const Eigen::Vector2d& q_s, double max_squared_distance,
                                    double& squared_distance) const {
    std::size_t index = kNone;
    const double query[2] = {q_s.x(), q_s.y()};
    nanoflann::KNNResultSet<double, std::size_t> result(1);
    result.init(&index, &squared_distance);
    squared_distance = max_squared_distance;  // the worst distance kept: farther points are not
    index_->findNeighbors(result, query, nanoflann::SearchParams());
    return result.size() > 0 ? index : kNone;
}

std::size_t ScanTree::NearestWithin(const Eigen::Vector2d& q_s, double max_squared_distance,
                                    std::size_t guess, double& squared_distance) const {
    if (guess != kNone) {
        const double guess_squared = (q_s - points_[guess]).squaredNorm();
        if (guess_squared < max_squared_distance) {
            if (in_beam_order_ && guess_squared < kWalkReachShare2 * q_s.squaredNorm()) {
                return NearestAlongScan(q_s, guess, guess_squared, squared_distance);
            }
            const std::size_t nearer = NearestWithin(q_s, guess_squared, squared_distance);
            if (nearer != kNone) return nearer;
            squared_distance = guess_squared;
            return guess;
        }
    }
    return NearestWithin(q_s, max_squared_distance, squared_distance);
}

// Why the walk finds the plain search's answer: a point nearer to q than r has a bearing within
// asin(r/|q|) of q's, so q.u > 0 and |q x u| < r for its direction u (q x u = |q| sin of the
// bearing difference). The guess lies in that wedge. Walking up from it, bearings rise; the first
// point with q x u >= r or q.u <= 0 is past the wedge's upper edge, and with r < |q|/2 and a span
// of at most half a turn no later point comes back into it. r only shrinks. Likewise downwards.
std::size_t ScanTree::NearestAlongScan(const Eigen::Vector2d& q_s, std::size_t guess,
                                       double guess_squared, double& squared_distance) const {
    std::size_t best = guess;
    squared_distance = guess_squared;
    double reach2 = guess_squared * (1.0 + kReachSlack);  // (q x u)^2 beyond it: past the wedge
    const auto visit = [&](std::size_t k) {
        const double d2 = (q_s - points_[k]).squaredNorm();
        if (d2 >= squared_distance) return;
        best = k;
        squared_distance = d2;
        reach2 = d2 * (1.0 + kReachSlack);
    };
    const auto across = [&](std::size_t k) {
        return q_s.x() * directions_[k].y() - q_s.y() * directions_[k].x();
    };
    for (std::size_t k = guess + 1; k < points_.size(); ++k) {
        const double a = across(k);
        if (q_s.dot(directions_[k]) <= 0.0 || (a > 0.0 && a * a >= reach2)) break;
        visit(k);
    }
    for (std::size_t k = guess; k-- > 0;) {
        const double a = across(k);
        if (q_s.dot(directions_[k]) <= 0.0 || (a < 0.0 && a * a >= reach2)) break;
        visit(k);
    }
    return best;
}

PairAssociation AssociatePair(const ScanTree& previous_tree,
                              const std::vector<Eigen::Vector2d>& previous_points_s,
                              const std::vector<Eigen::Matrix2d>& previous_information,
                              const std::vector<Eigen::Vector3d>& points_current_c,
                              const Pose& pose_previous, const Pose& pose_current,
                              const MountGeometry& mount, double alpha, double largest_variance_m2,
                              int point_stride, std::vector<std::size_t>& guesses) {
    // Current carriage frame -> previous sensor frame.
    const Eigen::Isometry3d T_previous_current =
        pose_previous.Transform().inverse() * pose_current.Transform();
    const Eigen::Matrix3d R_sc = mount.R_carriage_sensor.transpose();
    const Eigen::Matrix3d R = R_sc * T_previous_current.linear();
    const Eigen::Vector3d t = R_sc * (T_previous_current.translation() - mount.t_carriage_sensor);

    guesses.resize(points_current_c.size(), ScanTree::kNone);
    PairAssociation association;
    association.inliers.reserve(points_current_c.size() / static_cast<std::size_t>(point_stride) +
                                1);
    std::size_t last =
        ScanTree::kNone;  // the answer to the point before: a point's guess when it has none
    for (std::size_t i = 0; i < points_current_c.size();
         i += static_cast<std::size_t>(point_stride)) {
        const Eigen::Vector3d q = R * points_current_c[i] + t;
        double squared_distance = 0.0;
        const std::size_t guess = guesses[i] != ScanTree::kNone ? guesses[i] : last;
        const std::size_t j = previous_tree.NearestWithin(q.head<2>(), alpha * largest_variance_m2,
                                                          guess, squared_distance);
        if (j != ScanTree::kNone) guesses[i] = last = j;
        if (j == ScanTree::kNone) {
            ++association.outliers;
            association.nll_scans += alpha;
            continue;
        }
        const Eigen::Vector2d d = q.head<2>() - previous_points_s[j];
        const double mahalanobis = d.dot(previous_information[j] * d);
        if (mahalanobis < alpha) {
            association.inliers.push_back(
                {points_current_c[i], previous_points_s[j], previous_information[j]});
            association.nll_scans += mahalanobis;
        } else {
            ++association.outliers;
            association.nll_scans += alpha;
        }
    }
    return association;
}

}  // namespace sistr::mapping
