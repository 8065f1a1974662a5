#pragma once
// CARMEN robot logs (the public SICK LMS data sets of tests/data/lms-public, PROVENANCE.md there):
// FLASER and ROBOTLASER1 laser records and ODOM odometry, parsed into typed records. Angles in
// radians, lengths in metres, times in seconds as the log prints them (no clock repair here:
// carmen_import.hpp decides the recording's clock).
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sistr::recording {

struct Pose2 {  // planar pose in the log's world frame: m, m, rad
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
};

enum class CarmenLaserKind { kFlaser, kRobotLaser1 };

struct CarmenLaser {
    CarmenLaserKind kind = CarmenLaserKind::kFlaser;
    double ipc_timestamp_s = 0.0;
    double logger_timestamp_s = 0.0;
    // Beam i is at bearing start_angle_rad + i * res_rad from the laser's x axis (counter-
    // clockwise). FLASER carries no angles: the CARMEN convention gives start -pi/2 and res
    // pi/180 for 180/181 beams, pi/360 for 360/361. ROBOTLASER1 prints them (6 decimals).
    double start_angle_rad = 0.0;
    double fov_rad = 0.0;  // as the record states it (FLASER: (n - 1) * res)
    double res_rad = 0.0;
    std::vector<double> ranges_m;  // n ranges, no-return codes (81.83, 81.91) kept as printed
    Pose2 laser_pose;              // FLASER x y theta; ROBOTLASER1 laser_x laser_y laser_theta
    Pose2 robot_pose;  // FLASER odom_x odom_y odom_theta; ROBOTLASER1 robot_x robot_y robot_theta
    std::size_t line = 0;    // 1-based line in the file
    std::size_t record = 0;  // index among the kept laser and odometry records, in file order
};

struct CarmenOdometry {
    double ipc_timestamp_s = 0.0;
    double logger_timestamp_s = 0.0;
    Pose2 pose;
    std::size_t line = 0;
    std::size_t record = 0;
};

struct CarmenLog {
    std::string file;
    std::vector<CarmenLaser> lasers;
    std::vector<CarmenOdometry> odometry;  // the raw stream, gfs2log artefacts removed
    // gfs2log writes after every FLASER an ODOM line repeating its corrected pose, with a
    // timestamp that is 0 or uninitialised memory (1e-42 in intel-corrected): the ODOM line
    // directly after a FLASER whose pose equals the FLASER's pose is dropped and counted here.
    std::size_t gfs2log_artefacts = 0;
    // Record types read past (PARAM, NEFF, VERTEX2, EDGE2, SYNC, ...; "#" for comments, "" for
    // blank lines), with their line counts.
    std::map<std::string, std::size_t> skipped;
};

// Reads a CARMEN log, plain or gzip-compressed. Throws sistr::Error naming file, line and what
// is wrong: "FILE line L: FLASER with 180 ranges has 189 fields, expected 191", or
// "FILE line L: FLASER field 12 (r_11): 'abc' is not a number". Fields are numbered from 0, the
// record type being field 0; ranges r_1..r_n as the README numbers them.
CarmenLog ReadCarmenLog(const std::filesystem::path& file);

}  // namespace sistr::recording
