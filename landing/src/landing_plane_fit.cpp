#include "sistr/landing/landing_plane_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "sistr/core/error.hpp"
#include "window_moments.hpp"
#include "window_sums.hpp"

namespace sistr::landing {
namespace {

constexpr double kUndefined = std::numeric_limits<double>::quiet_NaN();

void CheckConfig(const PlaneFitConfig& config) {
    if (config.half_window_cells < 1 || config.stride_cells < 1 ||
        !(config.min_known_fraction > 0.0 && config.min_known_fraction <= 1.0)) {
        throw Error(
            "landing plane fit: needs a half window >= 1 cell, a stride >= 1 cell and a known "
            "fraction in "
            "(0, 1]; got " +
            std::to_string(config.half_window_cells) + ", " + std::to_string(config.stride_cells) +
            ", " + std::to_string(config.min_known_fraction));
    }
}

// Mean of the known heights: subtracted before squaring so that the moments stay small.
double ReferenceHeight(const ElevationGrid& grid) {
    double sum = 0.0;
    std::size_t n = 0;
    for (double z : grid.z_m) {
        if (!std::isnan(z)) sum += z, ++n;
    }
    return n == 0 ? 0.0 : sum / static_cast<double>(n);
}

void ResetMaps(const ElevationGrid& grid, const PlaneFitConfig& config, PlaneFitMaps& maps) {
    maps.rows = grid.rows;
    maps.cols = grid.cols;
    maps.half_window_cells = config.half_window_cells;
    maps.stride_cells = config.stride_cells;
    maps.lattice_rows = (grid.rows - 1) / config.stride_cells + 1;
    maps.lattice_cols = (grid.cols - 1) / config.stride_cells + 1;
    // Filled in lattice order by the fit: reserved, not initialised, so that every fresh page
    // is written once.
    maps.planes.clear();
    maps.planes.reserve(static_cast<std::size_t>(maps.lattice_rows) *
                        static_cast<std::size_t>(maps.lattice_cols));
}

// Equations (11)-(13) at every cell from its nearest lattice plane.
void FillCellMaps(const ElevationGrid& grid, PlaneFitMaps& maps) {
    for (HugePageVector<double>* map :
         {&maps.incidence_rad, &maps.smoothed_z_m, &maps.roughness_m}) {
        map->clear();
        map->reserve(grid.z_m.size());  // written cell by cell, in order
    }
    const int s = maps.stride_cells;
    for (int r = 0; r < grid.rows; ++r) {
        const int lr = maps.LatticeRow(r);
        for (int c = 0; c < grid.cols; ++c) {
            const int lc = maps.LatticeCol(c);
            const WindowPlane& plane =
                maps.planes[static_cast<std::size_t>(lr) * maps.lattice_cols + lc];
            if (!plane.valid) {
                maps.incidence_rad.push_back(kUndefined);
                maps.smoothed_z_m.push_back(kUndefined);
                maps.roughness_m.push_back(kUndefined);
                continue;
            }
            maps.incidence_rad.push_back(plane.incidence_rad);  // Equation (11)
            // Equation (12); at the plane's own cell it is the plane's centre height.
            const double z_s =
                (r == lr * s && c == lc * s)
                    ? plane.z_centre_m
                    : plane.SmoothedZ((c - lc * s) * grid.cell_m, (r - lr * s) * grid.cell_m);
            maps.smoothed_z_m.push_back(z_s);
            // Equation (13); NaN where Z is unknown.
            maps.roughness_m.push_back(std::abs(grid.At(r, c) - z_s));
        }
    }
}

}  // namespace

WindowPlane PlaneFromMoments(const Moments& s, double u_c, double v_c, double z_ref_m,
                             double cell_m, int window_area, double min_known_fraction) {
    WindowPlane plane;
    const double n = s[kN];
    plane.known_cells = static_cast<int>(std::lround(n));
    plane.full = plane.known_cells == window_area;
    if (n < 3.0 || n < min_known_fraction * window_area) return plane;
    const double mu = s[kU] / n, mv = s[kV] / n, mz = s[kZ] / n;
    // Central moments: the normal equations of z = mz + a (u - mu) + b (v - mv).
    const double cuu = s[kUU] - s[kU] * mu, cuv = s[kUV] - s[kU] * mv, cvv = s[kVV] - s[kV] * mv;
    const double cuz = s[kUZ] - s[kU] * mz, cvz = s[kVZ] - s[kV] * mz, czz = s[kZZ] - s[kZ] * mz;
    const double det = cuu * cvv - cuv * cuv;
    if (!(det > 1e-9 * cuu * cvv)) return plane;     // known cells (nearly) on one line
    const double a = (cuz * cvv - cvz * cuv) / det;  // dz per column
    const double b = (cvz * cuu - cuz * cuv) / det;  // dz per row
    plane.slope_x = a / cell_m;
    plane.slope_y = b / cell_m;
    plane.z_centre_m = z_ref_m + mz + a * (u_c - mu) + b * (v_c - mv);
    plane.rms_m = std::sqrt(std::max(0.0, czz - a * cuz - b * cvz) / n);
    // Equation (11) against W's z: acos(n_z) = atan(|grad z|), the same angle at a fraction of
    // the cost (this runs for every window).
    plane.incidence_rad =
        std::atan(std::sqrt(plane.slope_x * plane.slope_x + plane.slope_y * plane.slope_y));
    plane.valid = true;
    return plane;
}

int PaperStrideCells(double rotor_diameter_m, double cell_m) {
    return std::max(1, static_cast<int>(std::lround(rotor_diameter_m / 8.0 / cell_m)));
}

Eigen::Vector3d WindowPlane::Normal() const {
    return Eigen::Vector3d(-slope_x, -slope_y, 1.0).normalized();  // Equation (10)
}

double WindowPlane::IncidenceRad(const Eigen::Vector3d& geodetic_normal) const {
    const double cos_alpha =
        Normal().dot(geodetic_normal) / geodetic_normal.norm();  // Equation (11)
    return std::acos(std::clamp(cos_alpha, -1.0, 1.0));
}

double WindowPlane::SmoothedZ(double dx_m, double dy_m) const {
    // Equation (12) with the plane through (0, 0, z_centre): d = -n_z z_centre.
    const Eigen::Vector3d n = Normal();
    const double d = -n.z() * z_centre_m;
    return -(n.x() * dx_m + n.y() * dy_m + d) / n.z();
}

int PlaneFitMaps::LatticeRow(int r) const {
    return std::min(lattice_rows - 1, (r + stride_cells / 2) / stride_cells);
}
int PlaneFitMaps::LatticeCol(int c) const {
    return std::min(lattice_cols - 1, (c + stride_cells / 2) / stride_cells);
}
const WindowPlane& PlaneFitMaps::PlaneAt(int r, int c) const {
    return planes[static_cast<std::size_t>(LatticeRow(r)) * lattice_cols + LatticeCol(c)];
}

PlaneFitMaps FitPlanes(const ElevationGrid& grid, const PlaneFitConfig& config) {
    PlaneFitMaps maps;
    PlaneFitWorkspace workspace;
    FitPlanes(grid, config, maps, workspace);
    return maps;
}

void FitPlanes(const ElevationGrid& grid, const PlaneFitConfig& config, PlaneFitMaps& maps,
               PlaneFitWorkspace& workspace) {
    CheckConfig(config);
    ResetMaps(grid, config, maps);
    const double z_ref = ReferenceHeight(grid);
    // Cell indices from the grid's centre keep the position moments small (and exact integers).
    const int u0 = grid.cols / 2, v0 = grid.rows / 2;
    auto moments = [&](int r, int c, landing::Moments& m) {
        const double z = grid.At(r, c);
        if (std::isnan(z)) {
            m.fill(0.0);
        } else {
            landing::CellMoments(c - u0, r - v0, z - z_ref, m);
        }
    };
    const int h = config.half_window_cells, s = config.stride_cells;
    landing::WindowRowSums<landing::kMomentCount, decltype(moments)> sums(
        grid.rows, grid.cols, h, moments, workspace.window_sums);
    const int area = (2 * h + 1) * (2 * h + 1);
    landing::Moments window;
    for (int lr = 0; lr < maps.lattice_rows; ++lr) {
        const int r = lr * s;
        sums.MoveTo(r);
        for (int lc = 0; lc < maps.lattice_cols; ++lc) {
            const int c = lc * s;
            sums.Sum(c, window);
            maps.planes.push_back(landing::PlaneFromMoments(
                window, c - u0, r - v0, z_ref, grid.cell_m, area, config.min_known_fraction));
        }
    }
    FillCellMaps(grid, maps);
}

WindowPlane FitWindowDirect(const ElevationGrid& grid, int r, int c, int h,
                            double min_known_fraction) {
    landing::Moments sums{}, m;
    // Coordinates from the window's centre and heights from its centre cell (when known).
    const double z_ref = grid.Known(r, c) ? grid.At(r, c) : 0.0;
    for (int rr = std::max(0, r - h); rr < std::min(grid.rows, r + h + 1); ++rr) {
        for (int cc = std::max(0, c - h); cc < std::min(grid.cols, c + h + 1); ++cc) {
            const double z = grid.At(rr, cc);
            if (std::isnan(z)) continue;
            landing::CellMoments(cc - c, rr - r, z - z_ref, m);
            for (int k = 0; k < landing::kMomentCount; ++k) sums[k] += m[k];
        }
    }
    return landing::PlaneFromMoments(sums, 0.0, 0.0, z_ref, grid.cell_m, (2 * h + 1) * (2 * h + 1),
                                     min_known_fraction);
}

PlaneFitMaps FitPlanesDirect(const ElevationGrid& grid, const PlaneFitConfig& config) {
    CheckConfig(config);
    PlaneFitMaps maps;
    ResetMaps(grid, config, maps);
    for (int lr = 0; lr < maps.lattice_rows; ++lr) {
        for (int lc = 0; lc < maps.lattice_cols; ++lc) {
            maps.planes.push_back(
                FitWindowDirect(grid, lr * config.stride_cells, lc * config.stride_cells,
                                config.half_window_cells, config.min_known_fraction));
        }
    }
    FillCellMaps(grid, maps);
    return maps;
}

}  // namespace sistr::landing
