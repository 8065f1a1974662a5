#pragma once
// What the mapper refuses (errors) and what it reports but maps anyway (warnings): the bad input
// of issue 6 (scans without returns, gaps, non-finite poses, featureless scans).
#include <string>
#include <vector>

#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {

// Throws sistr::Error naming the scan (index and time) and the field for sizes that disagree,
// times that are not finite or do not increase, non-finite measured poses or mount, a
// configuration value out of range, or no scan with config.min_points returns.
void CheckMappingInput(const MappingInput& input, const MappingConfig& config);

// Stretches of scans with fewer than min_points returns, of featureless scans (returns along one
// line), and time gaps over 10 scan periods: one sentence each.
std::vector<std::string> ScanWarnings(const MappingInput& input, const MappingConfig& config);

// The consistent map's warnings: no link found (no return to an area seen link_min_gap_s
// before: the map is the consecutive alignment), and the links rejected, each named by its scans.
std::vector<std::string> LinkWarnings(const std::vector<ScanLink>& links,
                                      const std::vector<double>& t, const MappingConfig& config);

// Throws sistr::Error naming the first scan whose pose (6 doubles per scan) is not finite.
void CheckFinitePoses(const double* poses, std::size_t scans, const std::vector<double>& t);

// Smallest over largest eigenvalue of the tensor of unit tangents between neighbouring returns;
// 1 for returns spread over directions, 0 for returns on a line; 1 when there are too few.
double TangentSpread(const std::vector<Eigen::Vector2d>& points_s);

}  // namespace sistr::mapping
