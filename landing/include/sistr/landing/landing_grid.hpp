#pragma once
// The point-cloud map as a regular elevation grid (seed paper section 2.2, eqs. 6-9).
//
// Frames and units: points are in the world frame W (m, z up); the grid's rows run along +y and
// its columns along +x of W, cells are square with side cell_m (m). Cell (r, c) has its centre at
// (CellX(c), CellY(r)). A cell's value is the mean (or median) z (m) of the points that fall in it;
// cells without points are filled from measured cells within fill_radius_m (a normalised box
// filter, see docs/landing-zones.md) and cells farther than that from any point stay unknown (NaN).
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <vector>

namespace sistr::landing {

// Equation (6): C_w = 2 R tan(theta / 2), the footprint of one beam step at the mean range.
// angular_resolution_rad in (0, pi), mean_range_m > 0; throws sistr::Error otherwise.
double CellWidthFromScanner(double angular_resolution_rad, double mean_range_m);

// Equation (7): G_w = 2 R tan(f / 2), the swath at the mean range; +infinity for a field of view
// of pi or more (the LMS200's 180 deg), where the grid takes the map's extent instead.
double GridWidthFromScanner(double field_of_view_rad, double mean_range_m);

// Equation (8): n = G_w / C_w cells across the swath.
double CellsAcrossSwath(double grid_width_m, double cell_width_m);

struct ElevationGrid {
    int rows = 0;
    int cols = 0;
    double cell_m = 0.0;
    double x_mid_m = 0.0;  // world x, y of the grid's centre (the map's bounding-box centre)
    double y_mid_m = 0.0;
    std::vector<double> z_m;             // row-major, rows x cols; NaN where unknown
    std::vector<std::uint8_t> measured;  // 1 where at least one point fell in the cell

    std::size_t Index(int r, int c) const {
        return static_cast<std::size_t>(r) * static_cast<std::size_t>(cols) +
               static_cast<std::size_t>(c);
    }
    double At(int r, int c) const { return z_m[Index(r, c)]; }
    bool Known(int r, int c) const { return !std::isnan(z_m[Index(r, c)]); }
    double CellX(int c) const { return x_mid_m + (c + 0.5 - 0.5 * cols) * cell_m; }
    double CellY(int r) const { return y_mid_m + (r + 0.5 - 0.5 * rows) * cell_m; }
    // Equation (9): (r, c) = (v / C_w + G_h / 2, x / C_w + G_w / 2) with x, v measured from the
    // grid's centre and G_w, G_h in cells; floor() gives the cell containing the point.
    int RowOf(double y_m) const {
        return static_cast<int>(std::floor((y_m - y_mid_m) / cell_m + 0.5 * rows));
    }
    int ColOf(double x_m) const {
        return static_cast<int>(std::floor((x_m - x_mid_m) / cell_m + 0.5 * cols));
    }
};

// What a cell holds when several points fall in it.
enum class CellHeight {
    kMean,    // the least-squares value the plane fits assume (default)
    kMedian,  // ignores a minority of stray returns (smoke) among ground returns
};

struct GridConfig {
    double cell_m = 0.05;  // > 0
    CellHeight cell_height = CellHeight::kMean;
    double fill_radius_m = 0.10;  // >= 0: how far interpolation reaches from a measured cell
    // The map must span at least this in x and in y (the rotor diameter): a smaller map cannot
    // hold a landing site.
    double min_extent_m = 0.0;
    int max_cells = 64 * 1024 * 1024;  // refuse grids that would not fit in memory
};

// Bins the points (eq. 9) over their bounding box and fills the gaps. Throws sistr::Error for an
// empty cloud, a non-finite coordinate (naming the point's index), a map smaller than
// min_extent_m, an invalid config, or a grid above max_cells.
ElevationGrid BuildElevationGrid(const std::vector<Eigen::Vector3d>& points_w,
                                 const GridConfig& config);

// Cells of a grid the point cloud already defines on a raster (tests, benchmarks): z_m row-major
// rows x cols, NaN unknown; measured is 1 wherever z is known.
ElevationGrid GridFromHeights(int rows, int cols, double cell_m, std::vector<double> z_m,
                              double x_mid_m = 0.0, double y_mid_m = 0.0);

}  // namespace sistr::landing
