#pragma once
// Planar: the odometry's heading change over a span of scans against the corrected one,
//   r = ((x_b.yaw - x_a.yaw) - (y_b.yaw - y_a.yaw)) / sd
// (yaws unwrapped). Eq. 2 over a longer span, heading only.
#include <ceres/autodiff_cost_function.h>

#include "pose_math.hpp"

namespace sistr::mapping {

class HeadingSpanCost {
  public:
    HeadingSpanCost(double measured_change_rad, double sd_rad)
        : measured_(measured_change_rad), inv_sd_(1.0 / sd_rad) {}

    template <typename T>
    bool operator()(const T* a, const T* b, T* residual) const {
        residual[0] = (b[5] - a[5] - measured_) * inv_sd_;
        return true;
    }

    static ceres::CostFunction* Create(double measured_change_rad, double sd_rad) {
        return new ceres::AutoDiffCostFunction<HeadingSpanCost, 1, kPoseSize, kPoseSize>(
            new HeadingSpanCost(measured_change_rad, sd_rad));
    }

  private:
    double measured_;
    double inv_sd_;
};

}  // namespace sistr::mapping
