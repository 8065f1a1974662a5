#include "sistr/landing/landing_scan_flatness.hpp"

#include <algorithm>
#include <cmath>

namespace sistr::landing {

ScanFlatness CheckScanFlatness(const ProjectedScan& scan, const ScanFlatnessConfig& config) {
    ScanFlatness result;
    result.t = scan.t;
    // Across the scan: the sensor's y axis, levelled.
    Eigen::Vector3d across = scan.R_WS.col(1);
    across.z() = 0.0;
    if (across.norm() < 1e-6) across = Eigen::Vector3d::UnitY();  // scan plane horizontal
    across.normalize();
    const std::size_t n = scan.points_w.size();
    result.s_m.resize(n);
    result.z_m.resize(n);
    double s1 = 0, ss = 0, sz = 0, z1 = 0;
    int m = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d d = scan.points_w[i] - scan.sensor_w;
        result.s_m[i] = d.dot(across);
        result.z_m[i] = scan.points_w[i].z();
        if (std::abs(result.s_m[i]) > config.half_width_m) continue;
        ++m, s1 += result.s_m[i], ss += result.s_m[i] * result.s_m[i],
            sz += result.s_m[i] * result.z_m[i];
        z1 += result.z_m[i];
    }
    result.points_beneath = m;
    result.above_ground.assign(n, 0);
    if (m < std::max(config.min_points, 2)) {
        result.why = "too few returns beneath the aircraft (" + std::to_string(m) + ")";
        return result;
    }
    const double var = ss - s1 * s1 / m;
    result.line_a = var > 1e-12 ? (sz - s1 * z1 / m) / var : 0.0;
    result.line_b = (z1 - result.line_a * s1) / m;
    result.slope_deg = std::atan(std::abs(result.line_a)) * 180.0 / M_PI;
    for (std::size_t i = 0; i < n; ++i) {
        const double residual = result.z_m[i] - (result.line_a * result.s_m[i] + result.line_b);
        if (std::abs(result.s_m[i]) <= config.half_width_m) {
            result.max_residual_m = std::max(result.max_residual_m, std::abs(residual));
        }
        result.above_ground[i] = residual > config.max_residual_m ? 1 : 0;
    }
    if (result.slope_deg > config.max_slope_deg) {
        result.why = "ground beneath slopes " + std::to_string(result.slope_deg) + " deg";
    } else if (result.max_residual_m > config.max_residual_m) {
        result.why =
            "a return " + std::to_string(result.max_residual_m) + " m off the ground line beneath";
    } else {
        result.flat = true;
    }
    return result;
}

}  // namespace sistr::landing
