#include "patch_terms.hpp"

#include "patch_plane_cost.hpp"
#include "surface_patches.hpp"

namespace sistr::mapping {

PatchTerms::Counts PatchTerms::Replace(ceres::Problem& problem, std::vector<PoseBlock>& poses,
                                       const std::vector<std::vector<Eigen::Vector3d>>& points_c,
                                       const std::vector<double>& t, const MappingConfig& config) {
    RemoveFrom(problem);
    SurfacePatchSettings settings;
    settings.root_m = config.patch_root_m;
    settings.least_m = config.patch_least_m;
    settings.planar_rms_m = config.patch_planar_rms_m;
    settings.planar_max_m = config.patch_planar_max_m;
    settings.min_span_s = config.patch_min_span_s;
    settings.merge_angle_rad = config.patch_merge_angle_rad;
    std::vector<Pose> current;
    current.reserve(poses.size());
    for (const PoseBlock& b : poses) current.push_back(ToPose(b));
    Counts counts;
    for (const SurfacePatch& patch : FindSurfacePatches(points_c, t, current, settings)) {
        auto& plane =
            planes_.emplace_back(std::make_unique<std::array<double, 4>>(std::array<double, 4>{
                patch.normal.x(), patch.normal.y(), patch.normal.z(), patch.offset}));
        problem.AddParameterBlock(plane->data(), 3, &unit_normal_);
        problem.AddParameterBlock(plane->data() + 3, 1);
        for (const PatchObservation& observation : patch.observations) {
            terms_.push_back(problem.AddResidualBlock(
                PatchPlaneCost::Create(observation, config.patch_point_sd_m), nullptr,
                poses[observation.scan].data(), plane->data(), plane->data() + 3));
        }
        ++counts.patches;
        counts.observations += patch.observations.size();
    }
    return counts;
}

double PatchTerms::Nll(const ceres::Problem& problem) const {
    double nll = 0.0;
    for (ceres::ResidualBlockId id : terms_) {
        double cost = 0.0;
        problem.EvaluateResidualBlock(id, false, &cost, nullptr, nullptr);
        nll += cost;
    }
    return nll;
}

void PatchTerms::RemoveFrom(ceres::Problem& problem) {
    for (ceres::ResidualBlockId id : terms_) problem.RemoveResidualBlock(id);
    terms_.clear();
    for (auto& plane : planes_) {
        problem.RemoveParameterBlock(plane->data());
        problem.RemoveParameterBlock(plane->data() + 3);
    }
    planes_.clear();
}

}  // namespace sistr::mapping
