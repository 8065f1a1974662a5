#include "hazard_clearance.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace sistr::landing {
namespace {

std::vector<double> Scaled(std::vector<double> cells, double cell_m) {
    for (double& d : cells) d *= cell_m;
    return cells;
}

}  // namespace

std::vector<double> DistanceToHazardCells(int rows, int cols,
                                          const std::vector<unsigned char>& hazard) {
    // cv::distanceTransform measures to the nearest zero pixel and treats beyond the image as
    // free, so the mask is inverted here and the edge is added below.
    cv::Mat free_cells(rows, cols, CV_8UC1);
    for (std::size_t i = 0; i < hazard.size(); ++i) free_cells.data[i] = hazard[i] ? 0 : 1;
    cv::Mat distance;
    cv::distanceTransform(free_cells, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    std::vector<double> out(hazard.size());
    for (int r = 0; r < rows; ++r) {
        const float* row = distance.ptr<float>(r);
        for (int c = 0; c < cols; ++c) {
            // The first cell beyond the edge lies straight across it.
            const double edge = std::min({r + 1.0, c + 1.0, double(rows - r), double(cols - c)});
            const double d = row[c];
            // The float distance is sqrt(n) rounded, n an integer; n comes back exactly while
            // n < 2^22 (distances under 2048 cells), and the double sqrt of it is the exact one.
            out[static_cast<std::size_t>(r) * cols + c] =
                d < edge ? std::sqrt(std::round(d * d)) : edge;
        }
    }
    return out;
}

std::vector<double> HazardClearanceM(const ElevationGrid& grid, const PlaneFitMaps& planes,
                                     const LandingPlatform& platform) {
    const double max_slope_rad = platform.max_slope_deg * M_PI / 180.0;
    std::vector<unsigned char> hazard(grid.z_m.size());
    for (std::size_t i = 0; i < hazard.size(); ++i) {
        // NaN roughness (unknown cell, or no plane) fails both comparisons: a hazard.
        hazard[i] = !(planes.roughness_m[i] <= platform.max_roughness_m) ||
                    !(planes.incidence_rad[i] <= max_slope_rad);
    }
    return Scaled(DistanceToHazardCells(grid.rows, grid.cols, hazard), grid.cell_m);
}

std::vector<double> UnknownClearanceM(const ElevationGrid& grid) {
    std::vector<unsigned char> unknown(grid.z_m.size());
    for (std::size_t i = 0; i < unknown.size(); ++i) unknown[i] = std::isnan(grid.z_m[i]);
    return Scaled(DistanceToHazardCells(grid.rows, grid.cols, unknown), grid.cell_m);
}

}  // namespace sistr::landing
