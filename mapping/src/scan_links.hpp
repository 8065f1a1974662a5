#pragma once
// The pairs of non-consecutive scans that see the same surfaces (MappingLinks::kConsistent): a
// return to an area, found by the overlap of the scans' returns in world cells at the current
// poses, and for a 6-DOF map also by the closeness of the scan planes (eq. 3 compares in the
// earlier scan's plane, so the later scan's returns must lie in it). Nothing here reads a scene.
#include <Eigen/Core>
#include <vector>

#include "scan_association.hpp"
#include "sistr/core/pose.hpp"
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {

// points_c: each scan's returns in its carriage frame (empty: the scan gets no eq. 3 term);
// poses: the current estimate. Returns links a < b, b in time order, the overlap set, the
// solution's counts zero.
std::vector<ScanLink> FindScanLinks(const std::vector<std::vector<Eigen::Vector3d>>& points_c,
                                    const std::vector<double>& t, const std::vector<Pose>& poses,
                                    const MountGeometry& mount, const MappingConfig& config);

}  // namespace sistr::mapping
