#include "sistr/core/pose.hpp"

#include <algorithm>
#include <cmath>

namespace sistr {

Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
    return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
            Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
        .toRotationMatrix();
}

Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R) {
    // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch).
    const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    const double roll = std::atan2(R(2, 1), R(2, 2));
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    return {roll, pitch, yaw};
}

Eigen::Matrix3d Pose::Rotation() const { return RotationFromRpy(values[3], values[4], values[5]); }

Eigen::Isometry3d Pose::Transform() const {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Rotation();
    T.translation() = Translation();
    return T;
}

Pose Pose::FromTransform(const Eigen::Isometry3d& T_parent_frame) {
    const Eigen::Vector3d t = T_parent_frame.translation();
    const Eigen::Vector3d rpy = RpyFromRotation(T_parent_frame.linear());
    return FromXyzRpy(t.x(), t.y(), t.z(), rpy.x(), rpy.y(), rpy.z());
}

Pose Interpolate(const Pose& a, const Pose& b, double s) {
    Pose out;
    for (int i = 0; i < kAxisCount; ++i)
        out.values[i] = a.values[i] + s * (b.values[i] - a.values[i]);
    return out;
}

}  // namespace sistr
