// The recording -> point cloud step of `sistr lz RECORDING`: the recording is mapped first (the
// scan alignment of eqs. 1-5, mapping/src/), and each scan is placed at its corrected
// pose; a scan the mapper has no pose for falls back to its interpolated encoder pose.
#include <algorithm>
#include <cmath>
#include <map>

#include "sistr/core/error.hpp"
#include "sistr/landing/landing_point_cloud.hpp"
#include "sistr/landing/scan_projection.hpp"
#include "sistr/mapping/mapping_run.hpp"
#include "sistr/recording/recording.hpp"

namespace sistr::landing {

std::size_t RecordingPointCloud::Points() const {
    std::size_t n = 0;
    for (const ProjectedScan& scan : scans) n += scan.points_w.size();
    return n;
}

std::vector<Eigen::Vector3d> RecordingPointCloud::AllPoints() const {
    std::vector<Eigen::Vector3d> all;
    all.reserve(Points());
    for (const ProjectedScan& scan : scans)
        all.insert(all.end(), scan.points_w.begin(), scan.points_w.end());
    return all;
}

RecordingPointCloud ReadRecordingPointCloud(const std::filesystem::path& recording_dir,
                                            const RecordingWindow& window, ScanPoses poses) {
    // Spec section 3: what measures the world never reads the scene.
    const recording::Recording rec =
        recording::ReadRecording(recording_dir, {.read_scene = false, .need_scans = true});
    if (rec.gantry.empty())
        throw Error((recording_dir / "gantry.csv").string() +
                    ": no gantry samples to place the scans");
    const recording::SensorInfo& sensor = rec.metadata.sensor;
    const ScanGeometry geometry(sensor);

    // The mapper's corrected carriage pose per scan time (it never reads the scene either).
    std::map<double, Pose> corrected;
    if (poses == ScanPoses::kMapped) {
        const mapping::MappedRecording mapped = mapping::MapRecording(recording_dir);
        for (std::size_t i = 0; i < mapped.result.poses.size() && i < mapped.source.input.t.size();
             ++i) {
            corrected.emplace(mapped.source.input.t[i], mapped.result.poses[i]);
        }
    }

    RecordingPointCloud cloud;
    cloud.angular_resolution_rad = sensor.res_deg * M_PI / 180.0;
    double range_sum = 0.0;
    std::size_t returns = 0;
    for (std::size_t s = 0; s < rec.scans.Scans(); ++s) {
        const double t = rec.scans.t[s];
        if ((window.t_from_s && t < *window.t_from_s) || (window.t_to_s && t >= *window.t_to_s))
            continue;
        // Spec section 2: the encoder pose linearly interpolated at the scan's time.
        const auto after =
            std::lower_bound(rec.gantry.begin(), rec.gantry.end(), t,
                             [](const GantrySample& g, double time) { return g.t < time; });
        if (after == rec.gantry.end() || (after == rec.gantry.begin() && after->t > t)) continue;
        Pose pose = after->encoder;
        if (const auto it = corrected.find(t); it != corrected.end()) {
            pose = it->second;
        } else if (after->t > t) {
            const GantrySample& before = *(after - 1);
            pose =
                Interpolate(before.encoder, after->encoder, (t - before.t) / (after->t - before.t));
        }
        ProjectedScan scan = geometry.Project(t, pose, rec.scans.Row(s));
        for (const int beam : scan.beams) {
            range_sum +=
                rec.scans.Row(s)[static_cast<std::size_t>(beam)] * geometry.MetresPerUnit();
            ++returns;
        }
        cloud.scans.push_back(std::move(scan));
    }
    cloud.mean_range_m = returns == 0 ? 0.0 : range_sum / static_cast<double>(returns);
    return cloud;
}

}  // namespace sistr::landing
