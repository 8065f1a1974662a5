#pragma once
// Pose algebra for the cost functors, templated for Ceres' Jets. A pose block is
// [x, y, z, roll, pitch, yaw] (recording format: R = Rz(yaw) Ry(pitch) Rx(roll), C in W).
#include <ceres/rotation.h>

#include <cmath>
#include <numbers>

namespace sistr::mapping {

inline constexpr int kPoseSize = 6;

// An angle in [-pi, pi].
inline double WrapAngle(double angle_rad) {
    return std::remainder(angle_rad, 2.0 * std::numbers::pi);
}

// R (row-major 3x3) of the pose block's Euler angles.
template <typename T>
void RotationOfPose(const T* pose, T* R) {
    using std::cos;
    using std::sin;
    const T cr = cos(pose[3]), sr = sin(pose[3]);
    const T cp = cos(pose[4]), sp = sin(pose[4]);
    const T cy = cos(pose[5]), sy = sin(pose[5]);
    R[0] = cy * cp;
    R[1] = cy * sp * sr - sy * cr;
    R[2] = cy * sp * cr + sy * sr;
    R[3] = sy * cp;
    R[4] = sy * sp * sr + cy * cr;
    R[5] = sy * sp * cr - cy * sr;
    R[6] = -sp;
    R[7] = cp * sr;
    R[8] = cp * cr;
}

// c = a^T b for row-major 3x3 matrices (a or b may be plain doubles).
template <typename A, typename B, typename C>
void TransposeTimes(const A* a, const B* b, C* c) {
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) {
            c[3 * i + j] = a[i] * b[j] + a[3 + i] * b[3 + j] + a[6 + i] * b[6 + j];
        }
    }
}

// The rotation vector (angle-axis) of a row-major rotation matrix.
template <typename T>
void RotationVector(const T* R, T* angle_axis) {
    ceres::RotationMatrixToAngleAxis(ceres::RowMajorAdapter3x3(R), angle_axis);
}

}  // namespace sistr::mapping
