#pragma once
// Where the landing-zone analysis gets its world point cloud (W, m): a PLY map (the mapper's
// map.ply, or any standard PLY with float or double x y z vertex properties, ASCII or binary,
// read by recording/ply_points.hpp), or a recording whose scans are projected into W (spec
// sections 1-2).
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <vector>

namespace sistr::landing {

// One scan of a recording projected into W.
struct ProjectedScan {
    double t = 0.0;
    Eigen::Vector3d sensor_w = Eigen::Vector3d::Zero();  // the sensor's origin
    Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();  // sensor frame into W
    std::vector<Eigen::Vector3d> points_w;               // returns only
    std::vector<int> beams;                              // the beam of each point
};

struct RecordingPointCloud {
    std::vector<ProjectedScan> scans;
    double angular_resolution_rad = 0.0;  // the sensor's, for eq. (6)
    double mean_range_m = 0.0;            // over all returns, for eq. (6)
    std::size_t Points() const;
    std::vector<Eigen::Vector3d> AllPoints() const;
};

struct RecordingWindow {
    std::optional<double> t_from_s;  // scans with t >= this
    std::optional<double> t_to_s;    // scans with t < this
};

// Where each scan is placed: the mapper's corrected pose (the recording is mapped first, eqs.
// 1-5), or the encoder pose interpolated at the scan's time (spec section 2).
enum class ScanPoses { kMapped, kEncoder };

// The recording -> point cloud step: every scan projected from its pose,
// p_W = t_WC + R_WC (t_CS + R_CS r d_i); no-return beams skipped, scans outside the gantry's time
// span skipped. Reads the recording with the scene left unread.
RecordingPointCloud ReadRecordingPointCloud(const std::filesystem::path& recording_dir,
                                            const RecordingWindow& window = {},
                                            ScanPoses poses = ScanPoses::kMapped);

}  // namespace sistr::landing
