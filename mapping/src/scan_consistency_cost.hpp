#pragma once
// Eq. 3, scan consistency, for the associated (inlier) points of one pair of consecutive scans:
// each point z_t^i of the current scan, mapped into the previous scan's sensor frame, against
// its nearest point z_{t-1}^j there. Mapping z_t^i into the previous frame is the inverse of the
// paper's f (which maps the previous scan into the current frame) and leaves the same distance
// for a rigid f; it lets each scan keep one k-d tree in its own frame.
//   q = R_SC (T_{t-1}^-1 T_t p_C^i - t_CS),   |r_i|^2 = (q_xy - z_{t-1,xy}^j)^T B_j^-1 (...)
// with p_C^i the point in the current carriage frame, (R_SC, t_CS) the mount and B_j the
// previous point's covariance (point_information.hpp). Only the scan plane's two coordinates
// enter (B's out-of-plane variance is infinite, mapping.hpp).
#include <ceres/autodiff_cost_function.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "pose_math.hpp"

namespace sistr::mapping {

struct PointPair {
    Eigen::Vector3d p_current_c;   // z_t^i in the current carriage frame
    Eigen::Vector2d q_previous_s;  // its nearest z_{t-1}^j in the previous sensor frame
    Eigen::Matrix2d information;   // B_j^-1 there, m^-2
};

// The squared residuals of a pair sum to a quadratic form in w = [w_0; w_1], the rows
// w_r = [A_r, b_r] of the pair's affine map q_xy = A p + b (A = M R_rel, b = M (t_rel - t_CS), M
// the scan plane's rows of R_SC). With u_i = [p_i; 1] and G_i = diag(u_i^T, u_i^T) (A u_i = G_i w):
// sum_i (G_i w - q_i)^T W_i (G_i w - q_i) = w^T U w - 2 w^T v + const, U = sum G_i^T W_i G_i,
// v = sum G_i^T W_i q_i. With U = V L V^T that is |L^1/2 V^T w - L^-1/2 V^T v|^2 + const: 8
// residuals instead of two per point, the same cost, gradient and Hessian for the association
// held. (The points lie in one plane, so each row's block has rank 3; null directions drop.)
class ScanConsistencyCost {
  public:
    static constexpr int kResiduals = 8;

    // R_sensor_carriage row-major; t_carriage_sensor the mount's translation.
    ScanConsistencyCost(const std::vector<PointPair>& pairs, const double* R_sensor_carriage,
                        const Eigen::Vector3d& t_carriage_sensor)
        : t_cs_(t_carriage_sensor) {
        for (int k = 0; k < 6; ++k) M_[k] = R_sensor_carriage[k];  // the scan plane's two rows
        Reset(pairs);
    }

    // The pair's term for another association (no pairs: a term of 0). Lets one Ceres problem
    // serve every alternation of eq. 5.
    void Reset(const std::vector<PointPair>& pairs) {
        F_.setZero();
        g_.setZero();
        separable_ = !pairs.empty() && Isotropic(pairs);
        if (separable_) {
            FactorIsotropic(pairs);
        } else if (!pairs.empty()) {
            FactorGeneral(pairs);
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
        T w[8];
        for (int r = 0; r < 2; ++r) {
            for (int c = 0; c < 3; ++c) {
                w[4 * r + c] = M_[3 * r] * R_rel[c] + M_[3 * r + 1] * R_rel[3 + c] +
                               M_[3 * r + 2] * R_rel[6 + c];
            }
            w[4 * r + 3] =
                M_[3 * r] * t_rel[0] + M_[3 * r + 1] * t_rel[1] + M_[3 * r + 2] * t_rel[2];
        }
        // Isotropic B: F is block diagonal (one 4x4 block per row of the map), half the work.
        const int width = separable_ ? 4 : 8;
        for (int k = 0; k < 8; ++k) {
            const int first = separable_ ? 4 * (k / 4) : 0;
            T sum = -T(g_[k]);
            for (int c = first; c < first + width; ++c) sum += F_(k, c) * w[c];
            residual[k] = sum;
        }
        return true;
    }

    // The Ceres cost owning `functor` (kept by the caller to Reset it).
    static ceres::CostFunction* Create(ScanConsistencyCost* functor) {
        return new ceres::AutoDiffCostFunction<ScanConsistencyCost, kResiduals, kPoseSize,
                                               kPoseSize>(functor);
    }

  private:
    // Every pair's B^-1 the same multiple of I (point-to-point): the rows of the map decouple.
    static bool Isotropic(const std::vector<PointPair>& pairs) {
        const double w = pairs.front().information(0, 0);
        for (const PointPair& pair : pairs) {
            const Eigen::Matrix2d& W = pair.information;
            if (W(0, 0) != w || W(1, 1) != w || W(0, 1) != 0.0 || W(1, 0) != 0.0) return false;
        }
        return true;
    }

    // U = w I (x) sum u u^T: one 4x4 factorisation serves both rows.
    void FactorIsotropic(const std::vector<PointPair>& pairs) {
        const double w = pairs.front().information(0, 0);
        Eigen::Matrix4d U = Eigen::Matrix4d::Zero();
        Eigen::Matrix<double, 4, 2> v = Eigen::Matrix<double, 4, 2>::Zero();
        for (const PointPair& pair : pairs) {
            const Eigen::Vector4d u(pair.p_current_c.x(), pair.p_current_c.y(),
                                    pair.p_current_c.z(), 1.0);
            U.noalias() += w * (u * u.transpose());
            v.noalias() += w * u * pair.q_previous_s.transpose();
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eigen(U);
        const double floor = 1e-12 * std::max(eigen.eigenvalues().maxCoeff(), 1e-300);
        for (int k = 0; k < 4; ++k) {
            const double lambda = eigen.eigenvalues()[k];
            if (lambda <= floor) continue;
            const Eigen::Vector4d axis = eigen.eigenvectors().col(k);
            for (int r = 0; r < 2; ++r) {
                F_.block<1, 4>(4 * r + k, 4 * r) = std::sqrt(lambda) * axis.transpose();
                g_[4 * r + k] = axis.dot(v.col(r)) / std::sqrt(lambda);
            }
        }
    }

    void FactorGeneral(const std::vector<PointPair>& pairs) {
        Eigen::Matrix<double, 8, 8> U = Eigen::Matrix<double, 8, 8>::Zero();
        Eigen::Matrix<double, 8, 1> v = Eigen::Matrix<double, 8, 1>::Zero();
        for (const PointPair& pair : pairs) {
            const Eigen::Vector4d u(pair.p_current_c.x(), pair.p_current_c.y(),
                                    pair.p_current_c.z(), 1.0);
            const Eigen::Matrix4d uu = u * u.transpose();
            const Eigen::Matrix2d& W = pair.information;
            const Eigen::Vector2d Wq = W * pair.q_previous_s;
            for (int a = 0; a < 2; ++a) {
                for (int b = 0; b < 2; ++b) U.block<4, 4>(4 * a, 4 * b).noalias() += W(a, b) * uu;
                v.segment<4>(4 * a).noalias() += Wq[a] * u;
            }
        }
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 8, 8>> eigen(U);
        const double floor = 1e-12 * std::max(eigen.eigenvalues().maxCoeff(), 1e-300);
        for (int k = 0; k < 8; ++k) {
            const double lambda = eigen.eigenvalues()[k];
            if (lambda <= floor) continue;
            const Eigen::Matrix<double, 8, 1> axis = eigen.eigenvectors().col(k);
            F_.row(k) = std::sqrt(lambda) * axis.transpose();
            g_[k] = axis.dot(v) / std::sqrt(lambda);
        }
    }

    double M_[6];
    Eigen::Vector3d t_cs_;
    Eigen::Matrix<double, 8, 8> F_;  // L^1/2 V^T
    Eigen::Matrix<double, 8, 1> g_;  // L^-1/2 V^T v
    bool separable_ = false;
};

}  // namespace sistr::mapping
