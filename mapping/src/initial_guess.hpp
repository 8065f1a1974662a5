#pragma once
// The planar initial guess (pair_search.hpp): each consecutive pair's searched motion, chained
// from the first measured pose; z, roll and pitch stay as measured.
#include <cstddef>
#include <vector>

#include "pose_blocks.hpp"
#include "prepared_scans.hpp"

namespace sistr::mapping {

// Writes poses[1..] (poses[0] as given); returns the number of pairs whose yaw the search moved
// by more than half a step off the measured motion.
std::size_t SearchInitialPoses(const MappingInput& input, const PreparedScans& prepared,
                               const std::vector<PoseBlock>& measured,
                               const mapping::MountGeometry& mount, const MappingConfig& config,
                               std::vector<PoseBlock>& poses);

}  // namespace sistr::mapping
