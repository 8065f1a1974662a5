#pragma once
// A scan's returns on a surface patch (surface_patches.hpp) against the patch's plane, a
// landmark shared by every scan that sees it: with p = R q + t the return in W and (n, d) the
// plane, the points' squared distances sum_i (n . p_i - d)^2 / sd^2 are, exactly,
//   N [(n . (R c + t) - d)^2 + sum_k l_k (n . R u_k)^2] / sd^2
// (c the centroid, (l_k, u_k) the covariance's eigenpairs, carriage frame): four residuals for
// any number of points. The first ties the scan's height over a floor (its position along the
// normal), the others its tilt against the plane (a floor line's slope: roll).
#include <ceres/autodiff_cost_function.h>

#include <cmath>

#include "pose_math.hpp"
#include "surface_patches.hpp"

namespace sistr::mapping {

class PatchPlaneCost {
  public:
    static constexpr int kResiduals = 4;

    PatchPlaneCost(const PatchObservation& observation, double point_sd_m)
        : observation_(observation) {
        const double scale = 1.0 / point_sd_m;
        weights_[0] = scale * std::sqrt(observation.points);
        for (int k = 0; k < 3; ++k)
            weights_[k + 1] = scale * std::sqrt(observation.points * observation.variances[k]);
    }

    // pose: [x y z roll pitch yaw] of the carriage in W; normal: unit, in W; offset: d.
    template <typename T>
    bool operator()(const T* pose, const T* normal, const T* offset, T* residual) const {
        T R[9];
        RotationOfPose(pose, R);
        // R^T n: the normal in the carriage frame.
        T n_c[3];
        for (int j = 0; j < 3; ++j)
            n_c[j] = R[j] * normal[0] + R[3 + j] * normal[1] + R[6 + j] * normal[2];
        const Eigen::Vector3d& c = observation_.centroid_c;
        const T height = n_c[0] * c.x() + n_c[1] * c.y() + n_c[2] * c.z() + normal[0] * pose[0] +
                         normal[1] * pose[1] + normal[2] * pose[2] - offset[0];
        residual[0] = T(weights_[0]) * height;
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3d& u = observation_.axes[k];
            residual[k + 1] =
                T(weights_[k + 1]) * (n_c[0] * u.x() + n_c[1] * u.y() + n_c[2] * u.z());
        }
        return true;
    }

    static ceres::CostFunction* Create(const PatchObservation& observation, double point_sd_m) {
        return new ceres::AutoDiffCostFunction<PatchPlaneCost, kResiduals, kPoseSize, 3, 1>(
            new PatchPlaneCost(observation, point_sd_m));
    }

  private:
    PatchObservation observation_;
    double weights_[4];
};

}  // namespace sistr::mapping
