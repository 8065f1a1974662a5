#include "initial_guess.hpp"

#include <cmath>

namespace sistr::mapping {

std::size_t SearchInitialPoses(const MappingInput& input, const PreparedScans& prepared,
                               const std::vector<PoseBlock>& measured,
                               const mapping::MountGeometry& mount, const MappingConfig& config,
                               std::vector<PoseBlock>& poses) {
    const mapping::PairSearchSettings settings{config.pair_search_rad,
                                               config.pair_search_step_rad,
                                               config.point_sd_m,
                                               config.point_normal_sd_m,
                                               config.alpha,
                                               config.point_stride,
                                               config.differential_sd_m,
                                               config.differential_sd_rad};
    std::size_t reoriented = 0;
    for (std::size_t s = 1; s < measured.size(); ++s) {
        const mapping::PlanarMotion measured_motion =
            PlanarMotionBetween(measured[s - 1], measured[s]);
        mapping::PlanarMotion motion = measured_motion;
        if (prepared.trees[s - 1] && prepared.trees[s]) {
            motion =
                mapping::SearchPairMotion(*prepared.trees[s - 1], input.points_s[s - 1],
                                          prepared.points_c[s - 1], prepared.information[s - 1],
                                          prepared.points_c[s], measured_motion, mount, settings);
            // The search returns yaw in (-pi, pi]; keep the chain continuous with the measurement.
            motion.yaw = measured_motion.yaw + mapping::WrapAngle(motion.yaw - measured_motion.yaw);
            if (std::abs(motion.yaw - measured_motion.yaw) > 0.5 * config.pair_search_step_rad)
                ++reoriented;
        }
        poses[s] = ComposePlanar(poses[s - 1], motion, measured[s]);
    }
    return reoriented;
}

}  // namespace sistr::mapping
