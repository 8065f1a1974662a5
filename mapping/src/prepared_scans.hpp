#pragma once
// What the aligner builds once per scan before eq. 5: the returns in the carriage frame, the k-d
// tree eq. 3's association searches, and each return's B^-1 (point_information.hpp). A scan with
// fewer than config.min_points returns gets none of them (no eq. 3 term).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "scan_association.hpp"
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {

struct PreparedScans {
    std::vector<std::vector<Eigen::Vector3d>> points_c;     // returns in their carriage frame
    std::vector<std::unique_ptr<mapping::ScanTree>> trees;  // null: too few returns
    std::vector<std::vector<Eigen::Matrix2d>> information;  // B^-1 of each return
};

PreparedScans Prepare(const MappingInput& input, const MappingConfig& config,
                      const MountGeometry& mount);

}  // namespace sistr::mapping
