#include "sistr/landing/scan_projection.hpp"

#include <algorithm>
#include <cstddef>

namespace sistr::landing {

ScanGeometry::ScanGeometry(const recording::SensorInfo& sensor)
    : metres_per_unit_(recording::MetresPerUnit(sensor.units)),
      R_CS_(sensor.mount.Rotation()),
      t_CS_(sensor.mount.Translation()),
      d_S_(static_cast<std::size_t>(sensor.BeamCount())) {
    for (int i = 0; i < sensor.BeamCount(); ++i)
        d_S_[static_cast<std::size_t>(i)] = sensor.BeamDirection(i);
}

ProjectedScan ScanGeometry::Project(double t_s, const Pose& pose_wc,
                                    std::span<const std::int32_t> ranges) const {
    const Eigen::Matrix3d R_WC = pose_wc.Rotation();
    ProjectedScan scan;
    scan.t = t_s;
    scan.sensor_w = pose_wc.Translation() + R_WC * t_CS_;
    scan.R_WS = R_WC * R_CS_;
    const std::size_t beams = std::min(ranges.size(), d_S_.size());
    for (std::size_t i = 0; i < beams; ++i) {
        if (ranges[i] == 0) continue;  // no return
        const double r_m = ranges[i] * metres_per_unit_;
        scan.points_w.push_back(scan.sensor_w + scan.R_WS * (r_m * d_S_[i]));  // spec section 1
        scan.beams.push_back(static_cast<int>(i));
    }
    return scan;
}

}  // namespace sistr::landing
