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
    for (HugePageVector<double>* map :
         {&costs.slope, &costs.roughness, &costs.total, &costs.site}) {
        map->clear();
        map->reserve(grid.z_m.size());  // written cell by cell, in order
    }
    const double max_slope_rad = platform.max_slope_deg * kRadPerDeg;
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            const std::size_t i = grid.Index(r, c);
            const double slope = planes.incidence_rad[i] / max_slope_rad;
            const double roughness = planes.roughness_m[i] / platform.max_roughness_m;
            costs.slope.push_back(slope);
            costs.roughness.push_back(roughness);
            costs.total.push_back(platform.slope_weight * slope +
                                  platform.roughness_weight * roughness);
            costs.site.push_back(SiteCost(planes.PlaneAt(r, c), platform));
        }
    }
}

}  // namespace sistr::landing
