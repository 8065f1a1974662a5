#pragma once
// How far each cell is from the nearest hazard cell, by the exact Euclidean distance transform
// of Felzenszwalb and Huttenlocher ("Distance transforms of sampled functions", Theory of
// Computing 8, 2012): two passes of a 1-D lower envelope of parabolas, O(cells).
#include <vector>

#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

// Hazard cells: unknown, without a plane, rougher than the platform's limit (eq. 13) or on a
// plane steeper than its limit; beyond the grid's edge counts as hazard too. Distances in m
// from each cell's centre to the nearest hazard cell's centre, row-major.
std::vector<double> HazardClearanceM(const ElevationGrid& grid, const PlaneFitMaps& planes,
                                     const LandingPlatform& platform);

// Squared distances (in cells) to the nearest cell where `hazard` is set, row-major.
std::vector<double> SquaredDistanceToHazard(int rows, int cols,
                                            const std::vector<unsigned char>& hazard);

}  // namespace sistr::landing
