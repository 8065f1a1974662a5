#pragma once
// How far each cell is from the nearest hazard cell: the exact Euclidean distance transform
// (OpenCV's cv::distanceTransform, DIST_L2 with DIST_MASK_PRECISE: Felzenszwalb and
// Huttenlocher, "Distance transforms of sampled functions", Theory of Computing 8, 2012).
#include <vector>

#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

// Hazard cells: unknown, without a plane, rougher than the platform's limit (eq. 13) or on a
// plane steeper than its limit; beyond the grid's edge counts as hazard too. Distances in m
// from each cell's centre to the nearest hazard cell's centre, row-major.
std::vector<double> HazardClearanceM(const ElevationGrid& grid, const PlaneFitMaps& planes,
                                     const LandingPlatform& platform);

// Distance in m from each cell's centre to the nearest unknown cell or the grid's edge: what no
// plane makes safe, so a bound on every site's margin (landing_site_selection.hpp).
std::vector<double> UnknownClearanceM(const ElevationGrid& grid);

// Distances in cells from each cell's centre to the nearest cell where `hazard` is set, or to
// the first cell beyond the grid's edge when that is nearer (rows x cols, row-major). Exact:
// sqrt of the integer squared distance, as double.
std::vector<double> DistanceToHazardCells(int rows, int cols,
                                          const std::vector<unsigned char>& hazard);

}  // namespace sistr::landing
