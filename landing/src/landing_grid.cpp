#include "sistr/landing/landing_grid.hpp"

#include <algorithm>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <span>
#include <string>

#include "sistr/core/error.hpp"
#include "sistr/core/statistics.hpp"

namespace sistr::landing {
namespace {

constexpr double kEmptyCell = std::numeric_limits<double>::quiet_NaN();

void CheckConfig(const GridConfig& config) {
    if (!(config.cell_m > 0.0) || !std::isfinite(config.cell_m)) {
        throw Error("landing grid: cell size must be a finite number > 0 m, got " +
                    std::to_string(config.cell_m));
    }
    if (!(config.fill_radius_m >= 0.0) || !std::isfinite(config.fill_radius_m)) {
        throw Error("landing grid: fill radius must be >= 0 m, got " +
                    std::to_string(config.fill_radius_m));
    }
}

// Interpolation of empty cells: the mean of the measured cells in the (2k + 1)^2 square around
// the cell, a normalised box filter: the box sums (cv::boxFilter, unnormalised, zero beyond the
// grid) of the measured cells' count and of their heights, divided. An empty cell with no
// measured cell in its square stays unknown.
void FillGaps(ElevationGrid& grid, int k) {
    if (k <= 0) return;
    cv::Mat count(grid.rows, grid.cols, CV_64FC1), height(grid.rows, grid.cols, CV_64FC1);
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            const bool m = grid.measured[grid.Index(r, c)] != 0;
            count.at<double>(r, c) = m ? 1.0 : 0.0;
            height.at<double>(r, c) = m ? grid.At(r, c) : 0.0;
        }
    }
    const cv::Size box(2 * k + 1, 2 * k + 1);
    cv::Mat count_sum, height_sum;
    cv::boxFilter(count, count_sum, CV_64F, box, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    cv::boxFilter(height, height_sum, CV_64F, box, cv::Point(-1, -1), false, cv::BORDER_CONSTANT);
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            if (grid.measured[grid.Index(r, c)]) continue;
            const double n = count_sum.at<double>(r, c);
            if (n > 0.5) grid.z_m[grid.Index(r, c)] = height_sum.at<double>(r, c) / n;
        }
    }
}

}  // namespace

double CellWidthFromScanner(double angular_resolution_rad, double mean_range_m) {
    if (!(angular_resolution_rad > 0.0 && angular_resolution_rad < M_PI) || !(mean_range_m > 0.0) ||
        !std::isfinite(mean_range_m)) {
        throw Error(
            "landing grid: eq. (6) needs an angular resolution in (0, pi) rad and a mean range > 0 "
            "m, got " +
            std::to_string(angular_resolution_rad) + " rad and " + std::to_string(mean_range_m) +
            " m");
    }
    return 2.0 * mean_range_m * std::tan(0.5 * angular_resolution_rad);  // Equation (6)
}

double GridWidthFromScanner(double field_of_view_rad, double mean_range_m) {
    if (field_of_view_rad >= M_PI) return std::numeric_limits<double>::infinity();
    return 2.0 * mean_range_m * std::tan(0.5 * field_of_view_rad);  // Equation (7)
}

double CellsAcrossSwath(double grid_width_m, double cell_width_m) {
    return grid_width_m / cell_width_m;  // Equation (8)
}

ElevationGrid BuildElevationGrid(const std::vector<Eigen::Vector3d>& points_w,
                                 const GridConfig& config) {
    CheckConfig(config);
    if (points_w.empty()) throw Error("landing grid: the map has no points");
    Eigen::Vector2d lo(INFINITY, INFINITY), hi(-INFINITY, -INFINITY);
    for (std::size_t i = 0; i < points_w.size(); ++i) {
        const Eigen::Vector3d& p = points_w[i];
        if (!p.allFinite()) {
            throw Error("landing grid: point " + std::to_string(i) +
                        " has a non-finite coordinate (" + std::to_string(p.x()) + ", " +
                        std::to_string(p.y()) + ", " + std::to_string(p.z()) +
                        "); expected finite x, y, z in metres");
        }
        lo = lo.cwiseMin(p.head<2>());
        hi = hi.cwiseMax(p.head<2>());
    }
    const Eigen::Vector2d extent = hi - lo;
    if (extent.x() < config.min_extent_m || extent.y() < config.min_extent_m) {
        throw Error("landing grid: the map spans " + std::to_string(extent.x()) + " m x " +
                    std::to_string(extent.y()) + " m, smaller than the rotor diameter " +
                    std::to_string(config.min_extent_m) + " m");
    }
    ElevationGrid grid;
    grid.cell_m = config.cell_m;
    // floor(E / C) + 1 cells keep every point inside [0, n) once eq. (9) centres the grid; the
    // tolerance keeps an extent of a whole number of cells (up to rounding) at that number + 1,
    // so that points sampled at the cell pitch fall on cell centres.
    const double cols = std::floor(extent.x() / config.cell_m + 1e-9) + 1.0;
    const double rows = std::floor(extent.y() / config.cell_m + 1e-9) + 1.0;
    if (rows * cols > config.max_cells) {
        throw Error("landing grid: " + std::to_string(rows) + " x " + std::to_string(cols) +
                    " cells of " + std::to_string(config.cell_m) + " m exceed the limit of " +
                    std::to_string(config.max_cells) + " cells; choose a larger cell size");
    }
    grid.rows = static_cast<int>(rows);
    grid.cols = static_cast<int>(cols);
    grid.x_mid_m = 0.5 * (lo.x() + hi.x());
    grid.y_mid_m = 0.5 * (lo.y() + hi.y());
    const std::size_t n = static_cast<std::size_t>(grid.rows) * static_cast<std::size_t>(grid.cols);
    std::vector<std::uint32_t> cell_of(points_w.size());
    std::vector<std::uint32_t> count(n + 1, 0);
    for (std::size_t i = 0; i < points_w.size(); ++i) {
        const int r =
            std::clamp(grid.RowOf(points_w[i].y()), 0, grid.rows - 1);  // clamp: rounding at hi
        const int c = std::clamp(grid.ColOf(points_w[i].x()), 0, grid.cols - 1);
        cell_of[i] = static_cast<std::uint32_t>(grid.Index(r, c));
        ++count[cell_of[i] + 1];
    }
    grid.z_m.assign(n, kEmptyCell);
    grid.measured.assign(n, 0);
    if (config.cell_height == CellHeight::kMean) {
        std::vector<double> sum(n, 0.0);
        for (std::size_t i = 0; i < points_w.size(); ++i) sum[cell_of[i]] += points_w[i].z();
        for (std::size_t i = 0; i < n; ++i) {
            if (count[i + 1] != 0) grid.z_m[i] = sum[i] / count[i + 1], grid.measured[i] = 1;
        }
    } else {
        // Counting sort of the heights by cell, then each cell's median (the mean of the two
        // middle values for an even count), in place.
        std::vector<std::uint32_t> start(count.begin(), count.end());
        for (std::size_t i = 1; i <= n; ++i) start[i] += start[i - 1];
        std::vector<double> z(points_w.size());
        std::vector<std::uint32_t> next(start.begin(), start.end() - 1);
        for (std::size_t i = 0; i < points_w.size(); ++i) z[next[cell_of[i]]++] = points_w[i].z();
        for (std::size_t i = 0; i < n; ++i) {
            const std::size_t k = count[i + 1];
            if (k == 0) continue;
            grid.z_m[i] = MidpointMedianInPlace(std::span<double>(z).subspan(start[i], k));
            grid.measured[i] = 1;
        }
    }
    FillGaps(grid, static_cast<int>(std::ceil(config.fill_radius_m / config.cell_m - 1e-9)));
    return grid;
}

ElevationGrid GridFromHeights(int rows, int cols, double cell_m, std::vector<double> z_m,
                              double x_mid_m, double y_mid_m) {
    if (rows <= 0 || cols <= 0 || !(cell_m > 0.0) ||
        z_m.size() != static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols)) {
        throw Error(
            "landing grid: a raster needs rows, cols > 0, a cell > 0 m and rows x cols heights");
    }
    ElevationGrid grid;
    grid.rows = rows;
    grid.cols = cols;
    grid.cell_m = cell_m;
    grid.x_mid_m = x_mid_m;
    grid.y_mid_m = y_mid_m;
    grid.measured.resize(z_m.size());
    for (std::size_t i = 0; i < z_m.size(); ++i) grid.measured[i] = std::isnan(z_m[i]) ? 0 : 1;
    grid.z_m = std::move(z_m);
    return grid;
}

}  // namespace sistr::landing
