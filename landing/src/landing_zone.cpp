#include "sistr/landing/landing_zone.hpp"

#include <cmath>
#include <string>

#include "landing_costs.hpp"
#include "landing_site_selection.hpp"
#include "sistr/core/error.hpp"

namespace sistr::landing {
namespace {

void CheckPlatform(const LandingPlatform& p) {
    if (!(p.rotor_diameter_m > 0.0) || !std::isfinite(p.rotor_diameter_m)) {
        throw Error("landing zone: rotor diameter must be a finite number > 0 m, got " +
                    std::to_string(p.rotor_diameter_m));
    }
    if (!(p.max_slope_deg > 0.0 && p.max_slope_deg < 90.0)) {
        throw Error("landing zone: max slope must be in (0, 90) deg, got " +
                    std::to_string(p.max_slope_deg));
    }
    if (!(p.max_roughness_m > 0.0) || !std::isfinite(p.max_roughness_m)) {
        throw Error("landing zone: max roughness must be > 0 m, got " +
                    std::to_string(p.max_roughness_m));
    }
    if (!(p.slope_weight >= 0.0) || !(p.roughness_weight >= 0.0) || !(p.clearance_weight >= 0.0) ||
        !std::isfinite(p.slope_weight) || !std::isfinite(p.roughness_weight) ||
        !std::isfinite(p.clearance_weight)) {
        throw Error("landing zone: cost weights must be finite and >= 0");
    }
}

}  // namespace

double LandingCellSize(const LandingZoneConfig& config) {
    if (config.cell_m) return *config.cell_m;
    if (config.scanner) {
        return CellWidthFromScanner(config.scanner->angular_resolution_rad,
                                    config.scanner->mean_range_m);
    }
    throw Error(
        "landing zone: no cell size: give one, or the scanner's angular resolution and mean range "
        "(eq. 6)");
}

int RotorHalfWindowCells(double rotor_diameter_m, double cell_m) {
    return std::max(1, static_cast<int>(std::lround(0.5 * rotor_diameter_m / cell_m)));
}

LandingZone FindLandingZone(const std::vector<Eigen::Vector3d>& points_w,
                            const LandingZoneConfig& config) {
    CheckPlatform(config.platform);
    GridConfig grid_config;
    grid_config.cell_m = LandingCellSize(config);
    grid_config.fill_radius_m = config.fill_radius_m;
    grid_config.cell_height = config.cell_height;
    grid_config.min_extent_m = config.platform.rotor_diameter_m;
    grid_config.max_cells = config.max_cells;
    return FindLandingZoneOnGrid(BuildElevationGrid(points_w, grid_config),
                                 config);  // Equations (6)-(9)
}

LandingZone FindLandingZoneOnGrid(ElevationGrid grid, const LandingZoneConfig& config) {
    LandingZone zone = ComputeLandingCostMap(std::move(grid), config);
    zone.site = landing::SelectLandingSite(zone.grid, zone.planes, config.platform);
    return zone;
}

LandingZone ComputeLandingCostMap(ElevationGrid grid, const LandingZoneConfig& config) {
    LandingZone zone;
    zone.grid = std::move(grid);
    UpdateLandingCostMap(zone.grid, config, zone);
    return zone;
}

void UpdateLandingCostMap(const ElevationGrid& grid, const LandingZoneConfig& config,
                          LandingZone& zone) {
    CheckPlatform(config.platform);
    const int h = RotorHalfWindowCells(config.platform.rotor_diameter_m, grid.cell_m);
    const int side = 2 * h + 1;
    if (grid.rows < side || grid.cols < side) {
        throw Error("landing zone: the map is " + std::to_string(grid.rows) + " x " +
                    std::to_string(grid.cols) + " cells of " + std::to_string(grid.cell_m) +
                    " m, smaller than the rotor's " + std::to_string(side) + " x " +
                    std::to_string(side) + "-cell window (" +
                    std::to_string(config.platform.rotor_diameter_m) + " m)");
    }
    if (&zone.grid != &grid) zone.grid = grid;
    zone.config = config;
    zone.half_window_cells = h;
    PlaneFitConfig fit;
    fit.half_window_cells = h;
    fit.stride_cells =
        config.paper_stride ? PaperStrideCells(config.platform.rotor_diameter_m, grid.cell_m) : 1;
    fit.min_known_fraction = config.min_known_fraction;
    FitPlanes(zone.grid, fit, zone.planes, zone.workspace);  // Equations (10)-(13)
    landing::ComputeLandingCosts(zone.grid, zone.planes, config.platform, zone.costs);
    zone.site = LandingSite{};
    zone.site.reason = "no site chosen (cost map only)";
}

}  // namespace sistr::landing
