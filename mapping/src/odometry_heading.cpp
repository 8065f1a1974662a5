#include "odometry_heading.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>

#include "heading_span_cost.hpp"

namespace sistr::mapping {
namespace {

constexpr double kMadToSd = 1.4826;  // a normal distribution's sd over its MAD
constexpr double kMinSdRad = 1e-3;   // never firmer than this

double Median(std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

}  // namespace

double HeadingSpanSd(const std::vector<std::array<double, kPoseSize>>& poses,
                     const std::vector<std::array<double, kPoseSize>>& measured, std::size_t span) {
    if (span == 0 || poses.size() <= span || measured.size() != poses.size()) return 0.0;
    std::vector<double> d;
    d.reserve(poses.size() - span);
    for (std::size_t a = 0; a + span < poses.size(); ++a) {
        const std::size_t b = a + span;
        d.push_back((poses[b][5] - poses[a][5]) - (measured[b][5] - measured[a][5]));
    }
    const double median = Median(d);
    for (double& v : d) v = std::abs(v - median);
    return std::max(kMadToSd * Median(d), kMinSdRad);
}

double AddHeadingSpanTerms(ceres::Problem& problem,
                           std::vector<std::array<double, kPoseSize>>& poses,
                           const std::vector<std::array<double, kPoseSize>>& measured,
                           std::size_t span) {
    const double sd = HeadingSpanSd(poses, measured, span);
    if (sd <= 0.0) return 0.0;
    for (std::size_t a = 0; a + span < poses.size(); ++a) {
        const std::size_t b = a + span;
        problem.AddResidualBlock(HeadingSpanCost::Create(measured[b][5] - measured[a][5], sd),
                                 nullptr, poses[a].data(), poses[b].data());
    }
    return sd;
}

}  // namespace sistr::mapping
