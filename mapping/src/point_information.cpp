#include "point_information.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>

namespace sistr::mapping {

namespace {

constexpr int kHalfWindow = 2;              // neighbours each side in beam order
constexpr double kNeighbourRadiusM = 0.25;  // farther ones are another surface
constexpr double kNeighbourRadius2 = kNeighbourRadiusM * kNeighbourRadiusM;
constexpr double kLineRatio = 0.1;  // smallest / largest spread of a line-like neighbourhood

}  // namespace

std::vector<Eigen::Matrix2d> PointInformation(const std::vector<Eigen::Vector2d>& points_s,
                                              double sd_m, double normal_sd_m) {
    const Eigen::Matrix2d isotropic = Eigen::Matrix2d::Identity() / (sd_m * sd_m);
    std::vector<Eigen::Matrix2d> information(points_s.size(), isotropic);
    if (normal_sd_m <= 0.0) return information;
    const int n = static_cast<int>(points_s.size());
    for (int j = 0; j < n; ++j) {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        int count = 0;
        const int first = std::max(0, j - kHalfWindow), last = std::min(n - 1, j + kHalfWindow);
        for (int k = first; k <= last; ++k) {
            if ((points_s[k] - points_s[j]).squaredNorm() > kNeighbourRadius2) continue;
            mean += points_s[k];
            ++count;
        }
        if (count < 3) continue;
        mean /= count;
        Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
        for (int k = first; k <= last; ++k) {
            if ((points_s[k] - points_s[j]).squaredNorm() > kNeighbourRadius2) continue;
            const Eigen::Vector2d d = points_s[k] - mean;
            scatter.noalias() += d * d.transpose();
        }
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen;
        eigen.computeDirect(scatter);  // closed form: a 2x2 needs no iterations
        // No spread (repeated points) or no line: no surface direction to trust.
        if (eigen.eigenvalues()[1] <= 0.0 ||
            eigen.eigenvalues()[0] > kLineRatio * eigen.eigenvalues()[1])
            continue;
        const Eigen::Vector2d normal = eigen.eigenvectors().col(0);
        const Eigen::Matrix2d across = normal * normal.transpose();
        information[j] = across / (normal_sd_m * normal_sd_m) +
                         (Eigen::Matrix2d::Identity() - across) / (sd_m * sd_m);
    }
    return information;
}

double LargestPointVariance(double sd_m, double normal_sd_m) {
    const double sd = normal_sd_m > 0.0 ? std::max(sd_m, normal_sd_m) : sd_m;
    return sd * sd;
}

}  // namespace sistr::mapping
