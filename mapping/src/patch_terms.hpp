#pragma once
// The surface patches' planes (surface_patches.hpp) as terms of the aligner's one Ceres problem:
// found on the current poses, each a unit normal and an offset shared by the scans that see it,
// each scan's share a PatchPlaneCost. Replace() finds them again on better poses; the planes
// stay owned here, so RemoveFrom() must run before they go.
#include <ceres/ceres.h>

#include <array>
#include <memory>
#include <vector>

#include "pose_blocks.hpp"
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {

class PatchTerms {
  public:
    struct Counts {
        std::size_t patches = 0, observations = 0;
    };

    // The old planes out of `problem`, the new ones found on `poses` in.
    Counts Replace(ceres::Problem& problem, std::vector<PoseBlock>& poses,
                   const std::vector<std::vector<Eigen::Vector3d>>& points_c,
                   const std::vector<double>& t, const MappingConfig& config);
    // Half their squared norms, as Ceres' cost: their share of eq. 5's negative log likelihood.
    double Nll(const ceres::Problem& problem) const;
    void RemoveFrom(ceres::Problem& problem);

  private:
    ceres::SphereManifold<3> unit_normal_;
    std::vector<std::unique_ptr<std::array<double, 4>>> planes_;  // normal, offset
    std::vector<ceres::ResidualBlockId> terms_;
};

}  // namespace sistr::mapping
