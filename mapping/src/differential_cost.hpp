#pragma once
// Eq. 2, the differential model: the measured motion dy_t between consecutive scans against the
// corrected dx_t, D diagonal. The paper writes dy_t = y_t - y_{t-1}; we take the motion in the
// earlier pose's frame, which equals it while the attitude is constant and does not depend on the
// world frame the measurements are given in (odometry's frame is not the map's):
//   dp = R_{t-1}^T (p_t - p_{t-1}),  dR = R_{t-1}^T R_t
//   r = [ (dp_x - dp_y) / sd_m ;  Log(dR_y^T dR_x) / sd_rad ]
#include <ceres/autodiff_cost_function.h>

#include "pose_math.hpp"

namespace sistr::mapping {

class DifferentialCost {
  public:
    DifferentialCost(const double* measured_previous, const double* measured_current, double sd_m,
                     double sd_rad)
        : inv_sd_m_(1.0 / sd_m), inv_sd_rad_(1.0 / sd_rad) {
        double R_previous[9], R_current[9];
        RotationOfPose(measured_previous, R_previous);
        RotationOfPose(measured_current, R_current);
        const double dp_w[3] = {measured_current[0] - measured_previous[0],
                                measured_current[1] - measured_previous[1],
                                measured_current[2] - measured_previous[2]};
        for (int i = 0; i < 3; ++i) {
            dp_measured_[i] =
                R_previous[i] * dp_w[0] + R_previous[3 + i] * dp_w[1] + R_previous[6 + i] * dp_w[2];
        }
        TransposeTimes(R_previous, R_current, dR_measured_);
    }

    template <typename T>
    bool operator()(const T* previous, const T* current, T* residual) const {
        T R_previous[9], R_current[9], dR[9], R_error[9];
        RotationOfPose(previous, R_previous);
        RotationOfPose(current, R_current);
        const T dp_w[3] = {current[0] - previous[0], current[1] - previous[1],
                           current[2] - previous[2]};
        for (int i = 0; i < 3; ++i) {
            const T dp =
                R_previous[i] * dp_w[0] + R_previous[3 + i] * dp_w[1] + R_previous[6 + i] * dp_w[2];
            residual[i] = (dp - dp_measured_[i]) * inv_sd_m_;
        }
        TransposeTimes(R_previous, R_current, dR);
        TransposeTimes(dR_measured_, dR, R_error);
        RotationVector(R_error, residual + 3);
        for (int k = 3; k < 6; ++k) residual[k] *= inv_sd_rad_;
        return true;
    }

    static ceres::CostFunction* Create(const double* measured_previous,
                                       const double* measured_current, double sd_m, double sd_rad) {
        return new ceres::AutoDiffCostFunction<DifferentialCost, 6, kPoseSize, kPoseSize>(
            new DifferentialCost(measured_previous, measured_current, sd_m, sd_rad));
    }

  private:
    double dp_measured_[3];
    double dR_measured_[9];
    double inv_sd_m_;
    double inv_sd_rad_;
};

}  // namespace sistr::mapping
