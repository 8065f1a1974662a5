#include "landing_costs.hpp"

#include <cmath>
#include <limits>

namespace sistr::landing {
namespace {
constexpr double kNoCost = std::numeric_limits<double>::quiet_NaN();
constexpr double kRadPerDeg = M_PI / 180.0;
}  // namespace

double SiteCost(const WindowPlane& plane, const LandingPlatform& platform) {
    if (!plane.valid || !plane.full) return kNoCost;
    return platform.slope_weight * plane.incidence_rad / (platform.max_slope_deg * kRadPerDeg) +
           platform.roughness_weight * plane.rms_m / platform.max_roughness_m;
}

void ComputeLandingCosts(const ElevationGrid& grid, const PlaneFitMaps& planes,
                         const LandingPlatform& platform, LandingCosts& costs) {
    const std::size_t n = grid.z_m.size();
    costs.slope.resize(n);
    costs.roughness.resize(n);
    costs.total.resize(n);
    costs.site.resize(n);
    const double max_slope_rad = platform.max_slope_deg * kRadPerDeg;
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            const std::size_t i = grid.Index(r, c);
            costs.slope[i] = planes.incidence_rad[i] / max_slope_rad;
            costs.roughness[i] = planes.roughness_m[i] / platform.max_roughness_m;
            costs.total[i] = platform.slope_weight * costs.slope[i] +
                             platform.roughness_weight * costs.roughness[i];
            costs.site[i] = SiteCost(planes.PlaneAt(r, c), platform);
        }
    }
}

}  // namespace sistr::landing
