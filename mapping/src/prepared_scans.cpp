#include "prepared_scans.hpp"

#include "point_information.hpp"

namespace sistr::mapping {

PreparedScans Prepare(const MappingInput& input, const MappingConfig& config,
                      const mapping::MountGeometry& mount) {
    PreparedScans prepared;
    const std::size_t n = input.t.size();
    prepared.points_c.resize(n);
    prepared.trees.resize(n);
    prepared.information.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
        const auto& points = input.points_s[s];
        if (static_cast<int>(points.size()) < config.min_points) continue;
        prepared.points_c[s].reserve(points.size());
        for (const Eigen::Vector2d& p : points) {
            prepared.points_c[s].push_back(mount.R_carriage_sensor *
                                               Eigen::Vector3d(p.x(), p.y(), 0.0) +
                                           mount.t_carriage_sensor);
        }
        prepared.trees[s] = std::make_unique<mapping::ScanTree>(points);
        prepared.information[s] =
            mapping::PointInformation(points, config.point_sd_m, config.point_normal_sd_m);
    }
    return prepared;
}

}  // namespace sistr::mapping
