#pragma once
// Planes fitted to squares of the elevation grid the size of the rotor diameter (seed paper
// section 2.2, eqs. 10-13, after Johnson et al. 2002), at every cell or at a stride.
//
// Each window is (2 h + 1) x (2 h + 1) cells centred on its cell; its least-squares plane is
// z = z_centre + slope_x (x - x_c) + slope_y (y - y_c) over the window's known cells (x, y, z in
// W, m). FitPlanes gets every window's moments from running window sums (O(1) per window, in
// memory of one grid row); FitPlanesDirect sums each window cell by cell (O(h^2) per window),
// the naive reference.
#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "sistr/landing/huge_page_buffer.hpp"
#include "sistr/landing/landing_grid.hpp"

namespace sistr::landing {

struct PlaneFitConfig {
    int half_window_cells = 1;  // h >= 1: the window's side is 2 h + 1 cells
    // Planes are fitted at cells (i * stride, j * stride); a cell between takes its nearest
    // lattice cell's plane. 1: every cell; the paper's 1/8 rotor diameter: PaperStrideCells().
    int stride_cells = 1;
    // A window with fewer known cells than this fraction of its area has no plane (NaN).
    double min_known_fraction = 0.5;
};

// The paper's increment of 1/8 rotor diameter between planes, in cells (at least 1).
int PaperStrideCells(double rotor_diameter_m, double cell_m);

struct WindowPlane {
    double z_centre_m = 0.0;  // the plane's height at the window's centre cell
    double slope_x = 0.0;     // dz/dx (1)
    double slope_y = 0.0;     // dz/dy (1)
    double rms_m = 0.0;  // RMS residual of the window's known cells (the window's mean roughness)
    double incidence_rad = 0.0;  // IncidenceRad() against W's z, kept for the maps
    int known_cells = 0;
    bool full = false;  // the whole window lies inside the grid and every cell is known
    bool valid = false;

    // Equation (10): n . x + d = 0 with the unit normal n = (-slope_x, -slope_y, 1) / norm,
    // d = -n . x_centre.
    Eigen::Vector3d Normal() const;
    // Equation (11): alpha = acos(n . n_g / (|n| |n_g|)), n_g the geodetic normal (W's z).
    double IncidenceRad(const Eigen::Vector3d& geodetic_normal = Eigen::Vector3d::UnitZ()) const;
    // Equation (12): z_s = -(n_x x + n_y y + d) / n_z at (dx, dy) m from the window's centre.
    double SmoothedZ(double dx_m, double dy_m) const;
};

struct PlaneFitMaps {
    int rows = 0;
    int cols = 0;
    int half_window_cells = 1;
    int stride_cells = 1;
    int lattice_rows = 0;
    int lattice_cols = 0;
    HugePageVector<WindowPlane> planes;  // lattice_rows x lattice_cols, row-major
    // Per cell, from the cell's nearest lattice plane; NaN where there is none.
    HugePageVector<double> incidence_rad;  // eq. (11)
    HugePageVector<double> smoothed_z_m;   // eq. (12)
    HugePageVector<double> roughness_m;    // eq. (13): |Z(r, c) - Z_s(r, c)|

    // The lattice cell whose plane (r, c) takes, and that plane.
    int LatticeRow(int r) const;
    int LatticeCol(int c) const;
    const WindowPlane& PlaneAt(int r, int c) const;
};

// Memory kept between fits of grids of one size (the running window sums: 160 bytes a column),
// so that a map refitted as it grows does not pay for fresh pages every time.
struct PlaneFitWorkspace {
    std::vector<double> window_sums;
};

// Throws sistr::Error for h < 1, stride < 1 or a fraction outside (0, 1].
PlaneFitMaps FitPlanes(const ElevationGrid& grid, const PlaneFitConfig& config);
// The same into `maps`, reusing its buffers and the workspace's.
void FitPlanes(const ElevationGrid& grid, const PlaneFitConfig& config, PlaneFitMaps& maps,
               PlaneFitWorkspace& workspace);
PlaneFitMaps FitPlanesDirect(const ElevationGrid& grid, const PlaneFitConfig& config);

// The direct fit of one window centred on (r, c): the naive per-window least squares.
WindowPlane FitWindowDirect(const ElevationGrid& grid, int r, int c, int half_window_cells,
                            double min_known_fraction = 0.5);

}  // namespace sistr::landing
