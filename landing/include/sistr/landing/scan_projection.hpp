#pragma once
// One scan from its carriage pose into W (spec section 1): p_W = t_WC + R_WC (t_CS + R_CS r d_i),
// d_i the beam's direction in the sensor frame S, r its range (m). Shared by the recording's point
// cloud and the operator's console, which checks each live scan's flatness (Fig. 8) with it.
#include <cstdint>
#include <span>
#include <vector>

#include "sistr/core/pose.hpp"
#include "sistr/landing/landing_point_cloud.hpp"
#include "sistr/recording/sensor_info.hpp"

namespace sistr::landing {

// The sensor's geometry, worked out once per recording (or run) rather than per scan.
class ScanGeometry {
  public:
    explicit ScanGeometry(const recording::SensorInfo& sensor);

    // `ranges` in the recording's units, 0 = no return (skipped); pose_wc: the carriage in W.
    ProjectedScan Project(double t_s, const Pose& pose_wc,
                          std::span<const std::int32_t> ranges) const;
    int BeamCount() const { return static_cast<int>(d_S_.size()); }
    double MetresPerUnit() const { return metres_per_unit_; }

  private:
    double metres_per_unit_;
    Eigen::Matrix3d R_CS_;
    Eigen::Vector3d t_CS_;
    std::vector<Eigen::Vector3d> d_S_;  // per beam, unit vectors in S
};

}  // namespace sistr::landing
