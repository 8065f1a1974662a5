#pragma once
// Safe landing zone identification (seed paper section 2.2, Fig. 3, after Johnson et al. 2002):
// the world point cloud (W, m, z up) -> elevation grid (eqs. 6-9) -> rotor-sized plane fits
// (eqs. 10-12) -> roughness (eq. 13) and slope -> cost map -> of the sites where the whole
// rotor disc is safe, the one with the most margin to the nearest hazard (the lowest cost among
// equals). docs/landing-zones.md gives the method and its choices.
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "sistr/landing/landing_grid.hpp"
#include "sistr/landing/landing_plane_fit.hpp"

namespace sistr::landing {

// What a platform tolerates. Weights make roughness dominant (the paper: obstacle-rich areas
// are avoided first, then steep ones).
struct LandingPlatform {
    std::string name = "SR100";
    double rotor_diameter_m = 2.0;  // Rotomotion SR100 (seed paper section 4)
    double max_slope_deg = 10.0;    // assumed: skid-gear helicopter slope limit
    double max_roughness_m = 0.10;  // assumed: what the skids and tail clear
    double slope_weight = 1.0;
    double roughness_weight = 10.0;
    // The site cost adds clearance_weight * max(0, 1 - (d - D / 2) / (D / 2)), d the distance
    // from the centre to the nearest hazard cell of the cost maps (unknown, or beyond a limit),
    // D the rotor diameter. The cost decides among the safe sites whose margins are within a
    // cell of the largest (the margin decides first: docs/landing-zones.md, step 9).
    double clearance_weight = 1.0;

    static LandingPlatform Sr100() { return {}; }
};

// The scanner that made the map, for the cell size of eq. (6).
struct ScannerGeometry {
    double angular_resolution_rad = 0.0;
    double mean_range_m = 0.0;
};

struct LandingZoneConfig {
    LandingPlatform platform;
    std::optional<double> cell_m;            // given; else eq. (6) from `scanner`
    std::optional<ScannerGeometry> scanner;  // used when cell_m is empty
    double fill_radius_m = 0.10;             // interpolation reach (landing_grid.hpp)
    CellHeight cell_height = CellHeight::kMean;
    bool paper_stride = false;        // planes every 1/8 rotor diameter instead of every cell
    double min_known_fraction = 0.5;  // windows with less known have no plane (shown unknown)
    int max_cells = 64 * 1024 * 1024;
};

struct LandingSite {
    bool found = false;
    std::string reason;  // why no site fits, when !found
    int row = -1, col = -1;
    double x_m = 0.0, y_m = 0.0, z_m = 0.0;  // the rotor disc's centre on the fitted plane, W
    double cost = 0.0;                       // LandingCosts::site plus the clearance term
    double slope_deg = 0.0;                  // incidence angle of the site's plane, eq. (11)
    double roughness_m = 0.0;      // largest |z - plane| over the rotor disc (the max residual)
    double rms_roughness_m = 0.0;  // the window's RMS residual (eq. 13's mean)
    double margin_m = 0.0;         // from the disc's rim to the nearest cell off the site's plane
                                   // by more than max_roughness_m, or unknown, or the grid's edge
                                   // (what the site is chosen for the most of)
    std::string margin_to;         // what that nearest hazard is: "map edge", "unknown cell",
                                   // "cell off the plane"
    double clearance_m = 0.0;      // from the centre to the nearest hazard cell of the cost maps
};

// Per-cell cost maps (rows x cols, NaN where unknown), the panels d-f of Fig. 3.
struct LandingCosts {
    HugePageVector<double> slope;      // incidence / max slope (1 at the limit)
    HugePageVector<double> roughness;  // eq. (13) roughness / max roughness
    HugePageVector<double> total;      // slope_weight * slope + roughness_weight * roughness
    // Cost of a rotor site centred on the cell: slope_weight * alpha / max + roughness_weight *
    // window RMS / max; NaN where the window is not whole (unknown cells, or off the grid).
    HugePageVector<double> site;
};

struct LandingZone {
    LandingZoneConfig config;
    ElevationGrid grid;
    PlaneFitMaps planes;
    LandingCosts costs;
    LandingSite site;
    int half_window_cells = 0;
    PlaneFitWorkspace workspace;  // kept for the next UpdateLandingCostMap
};

// Throws sistr::Error for a rotor diameter <= 0 (or not finite), invalid thresholds, an empty
// map, NaN coordinates, a map smaller than the rotor, or no way to size the cells.
LandingZone FindLandingZone(const std::vector<Eigen::Vector3d>& points_w,
                            const LandingZoneConfig& config);

// The same from a grid already built (tests and benchmarks on rasters).
LandingZone FindLandingZoneOnGrid(ElevationGrid grid, const LandingZoneConfig& config);

// The cost map alone (planes, eqs. 10-13, and costs at full resolution or the stride), without
// choosing a site: zone.site.found is false. FindLandingZoneOnGrid is this plus the choice.
LandingZone ComputeLandingCostMap(ElevationGrid grid, const LandingZoneConfig& config);
// The same into `zone`, reusing its memory: a map recomputed as it grows (same grid size) pays
// for no fresh pages, which on a loaded machine cost more than the arithmetic.
void UpdateLandingCostMap(const ElevationGrid& grid, const LandingZoneConfig& config,
                          LandingZone& zone);

// The cell size FindLandingZone uses for `config` (the given one, else eq. 6).
double LandingCellSize(const LandingZoneConfig& config);

// Half window h: the (2 h + 1)-cell square nearest the rotor diameter (at least 1).
int RotorHalfWindowCells(double rotor_diameter_m, double cell_m);

}  // namespace sistr::landing
