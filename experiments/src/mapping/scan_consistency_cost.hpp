#pragma once
// Eq. 3, scan consistency, for the associated (inlier) points of one pair of consecutive scans:
// each point z_t^i of the current scan, mapped into the previous scan's sensor frame, against
// its nearest point z_{t-1}^j there. Mapping z_t^i into the previous frame is the inverse of the
// paper's f (which maps the previous scan into the current frame) and leaves the same distance
// for a rigid f; it lets each scan keep one k-d tree in its own frame.
//   q = R_SC (T_{t-1}^-1 T_t p_C^i - t_CS),   r_i = (q_xy - z_{t-1,xy}^j) / sd
// with p_C^i the point in the current carriage frame and (R_SC, t_CS) the mount. Only the scan
// plane's two coordinates enter (B's out-of-plane variance is infinite, mapping.hpp).
#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "pose_math.hpp"

namespace sistr::experiments::mapping {

struct PointPair {
    Eigen::Vector3d p_current_c;   // z_t^i in the current carriage frame
    Eigen::Vector2d q_previous_s;  // its nearest z_{t-1}^j in the previous sensor frame
};

// The squared residuals of a pair sum to a quadratic form in the rows w_r = [A_r, b_r] of the
// pair's affine map q_xy = A p + b (A = M R_rel, b = M (t_rel - t_CS), M the scan plane's rows of
// R_SC): sum_i (w_r . u_i - q_ir)^2 = w_r^T U w_r - 2 w_r^T v_r + const, with u_i = [p_i; 1],
// U = sum u_i u_i^T, v_r = sum u_i q_ir. With U = V L V^T that is |L^1/2 V^T w_r - L^-1/2 V^T v_r|^2
// + const: 4 residuals per row instead of one per point, the same cost, gradient and Hessian for
// the association held. (The points lie in one plane, so U has rank 3; its null direction drops.)
class ScanConsistencyCost {
  public:
    static constexpr int kResiduals = 8;

    // R_sensor_carriage row-major; t_carriage_sensor the mount's translation.
    ScanConsistencyCost(const std::vector<PointPair>& pairs, const double* R_sensor_carriage,
                        const Eigen::Vector3d& t_carriage_sensor, double sd_m)
        : t_cs_(t_carriage_sensor) {
        for (int k = 0; k < 6; ++k) M_[k] = R_sensor_carriage[k];  // the scan plane's two rows
        Eigen::Matrix4d U = Eigen::Matrix4d::Zero();
        Eigen::Matrix<double, 4, 2> v = Eigen::Matrix<double, 4, 2>::Zero();
        for (const PointPair& pair : pairs) {
            const Eigen::Vector4d u(pair.p_current_c.x(), pair.p_current_c.y(), pair.p_current_c.z(), 1.0);
            U.noalias() += u * u.transpose();
            v.noalias() += u * pair.q_previous_s.transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(U);
        const double floor = 1e-12 * std::max(eigen.eigenvalues().maxCoeff(), 1e-300);
        F_.setZero();
        g_.setZero();
        for (int k = 0; k < 4; ++k) {
            const double lambda = eigen.eigenvalues()[k];
            if (lambda <= floor) continue;
            const Eigen::Vector4d axis = eigen.eigenvectors().col(k);
            F_.row(k) = std::sqrt(lambda) / sd_m * axis.transpose();
            for (int r = 0; r < 2; ++r) g_(k, r) = axis.dot(v.col(r)) / (std::sqrt(lambda) * sd_m);
        }
    }

    template <typename T>
    bool operator()(const T* previous, const T* current, T* residual) const {
        T R_previous[9], R_current[9], R_rel[9];
        RotationOfPose(previous, R_previous);
        RotationOfPose(current, R_current);
        TransposeTimes(R_previous, R_current, R_rel);
        const T dp_w[3] = {current[0] - previous[0], current[1] - previous[1],
                           current[2] - previous[2]};
        T t_rel[3];
        for (int i = 0; i < 3; ++i) {
            t_rel[i] = R_previous[i] * dp_w[0] + R_previous[3 + i] * dp_w[1] +
                       R_previous[6 + i] * dp_w[2] - t_cs_[i];
        }
        for (int r = 0; r < 2; ++r) {
            T w[4];
            for (int c = 0; c < 3; ++c) {
                w[c] = M_[3 * r] * R_rel[c] + M_[3 * r + 1] * R_rel[3 + c] + M_[3 * r + 2] * R_rel[6 + c];
            }
            w[3] = M_[3 * r] * t_rel[0] + M_[3 * r + 1] * t_rel[1] + M_[3 * r + 2] * t_rel[2];
            for (int k = 0; k < 4; ++k) {
                residual[4 * r + k] =
                    F_(k, 0) * w[0] + F_(k, 1) * w[1] + F_(k, 2) * w[2] + F_(k, 3) * w[3] - g_(k, r);
            }
        }
        return true;
    }

    static ceres::CostFunction* Create(const std::vector<PointPair>& pairs, const double* R_sensor_carriage,
                                       const Eigen::Vector3d& t_carriage_sensor, double sd_m) {
        return new ceres::AutoDiffCostFunction<ScanConsistencyCost, kResiduals, kPoseSize, kPoseSize>(
            new ScanConsistencyCost(pairs, R_sensor_carriage, t_carriage_sensor, sd_m));
    }

  private:
    double M_[6];
    Eigen::Vector3d t_cs_;
    Eigen::Matrix4d F_;                 // L^1/2 V^T / sd
    Eigen::Matrix<double, 4, 2> g_;     // L^-1/2 V^T v_r / sd
};

}  // namespace sistr::experiments::mapping
