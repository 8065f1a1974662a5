#include "scan_association.hpp"

namespace sistr::experiments::mapping {

ScanTree::ScanTree(const std::vector<Eigen::Vector2d>& points_s)
    : points_(points_s),
      index_(std::make_unique<Index>(2, *this, nanoflann::KDTreeSingleIndexAdaptorParams(10))) {
    index_->buildIndex();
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

std::size_t ScanTree::NearestWithin(const Eigen::Vector2d& q_s, double max_squared_distance, std::size_t guess,
                                    double& squared_distance) const {
    if (guess != kNone) {
        const double guess_squared = (q_s - points_[guess]).squaredNorm();
        if (guess_squared < max_squared_distance) {
            const std::size_t nearer = NearestWithin(q_s, guess_squared, squared_distance);
            if (nearer != kNone) return nearer;
            squared_distance = guess_squared;
            return guess;
        }
    }
    return NearestWithin(q_s, max_squared_distance, squared_distance);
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
    const Eigen::Vector3d t =
        R_sc * (T_previous_current.translation() - mount.t_carriage_sensor);

    guesses.resize(points_current_c.size(), ScanTree::kNone);
    PairAssociation association;
    association.inliers.reserve(points_current_c.size() / static_cast<std::size_t>(point_stride) + 1);
    for (std::size_t i = 0; i < points_current_c.size(); i += static_cast<std::size_t>(point_stride)) {
        const Eigen::Vector3d q = R * points_current_c[i] + t;
        double squared_distance = 0.0;
        const std::size_t j =
            previous_tree.NearestWithin(q.head<2>(), alpha * largest_variance_m2, guesses[i], squared_distance);
        if (j != ScanTree::kNone) guesses[i] = j;
        if (j == ScanTree::kNone) {
            ++association.outliers;
            association.nll_scans += alpha;
            continue;
        }
        const Eigen::Vector2d d = q.head<2>() - previous_points_s[j];
        const double mahalanobis = d.dot(previous_information[j] * d);
        if (mahalanobis < alpha) {
            association.inliers.push_back({points_current_c[i], previous_points_s[j], previous_information[j]});
            association.nll_scans += mahalanobis;
        } else {
            ++association.outliers;
            association.nll_scans += alpha;
        }
    }
    return association;
}

}  // namespace sistr::experiments::mapping
