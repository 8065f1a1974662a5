#pragma once
// Eq. 1, the pose prior: the measured carriage pose y_t against the corrected x_t, A diagonal.
//   r = [ (p_x - p_y) / sd_m ;  Log(R_y^T R_x) / sd_rad ]
// The rotation part is the rotation vector of the error rotation: equal to the paper's
// difference of Euler angles to first order, and free of the yaw wrap of a robot that turns.
#include <ceres/autodiff_cost_function.h>

#include "pose_math.hpp"

namespace sistr::mapping {

class PosePriorCost {
  public:
    PosePriorCost(const double* measured_pose, double sd_m, double sd_rad)
        : inv_sd_m_(1.0 / sd_m), inv_sd_rad_(1.0 / sd_rad) {
        for (int k = 0; k < 3; ++k) p_measured_w_[k] = measured_pose[k];
        RotationOfPose(measured_pose, R_w_measured_);
    }

    template <typename T>
    bool operator()(const T* pose, T* residual) const {
        for (int k = 0; k < 3; ++k) residual[k] = (pose[k] - p_measured_w_[k]) * inv_sd_m_;
        T R_w_c[9], R_error[9];
        RotationOfPose(pose, R_w_c);
        TransposeTimes(R_w_measured_, R_w_c, R_error);
        RotationVector(R_error, residual + 3);
        for (int k = 3; k < 6; ++k) residual[k] *= inv_sd_rad_;
        return true;
    }

    static ceres::CostFunction* Create(const double* measured_pose, double sd_m, double sd_rad) {
        return new ceres::AutoDiffCostFunction<PosePriorCost, 6, kPoseSize>(
            new PosePriorCost(measured_pose, sd_m, sd_rad));
    }

  private:
    double p_measured_w_[3];
    double R_w_measured_[9];
    double inv_sd_m_;
    double inv_sd_rad_;
};

}  // namespace sistr::mapping
