#pragma once
// A CARMEN log (carmen_log.hpp) as a recording (docs/recording-format.md), planar:
// the carriage pose is the robot's (x, y, 0, 0, 0, theta) in the log's world frame, the sensor
// scans in the carriage's x-y plane. docs/carmen.md gives the beam mapping, the clock and the
// poses; recording.json's extra key "carmen" states the choices made for each file.
#include <filesystem>
#include <optional>
#include <vector>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/recording/carmen_clock.hpp"
#include "sistr/recording/carmen_log.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scans_csv.hpp"

namespace sistr::recording {

// LMS2xx cm mode: values 8183..8191 are codes, not ranges (ros-drivers/sicktoolbox_wrapper,
// citing p.124 of the SICK LMS2xx telegram listing); the largest range it reports is 81.82 m.
inline constexpr double kCarmenFirstCodeM = 81.83;
inline constexpr double kCarmenMaxRangeM = 81.82;

struct CarmenImportOptions {
    // Logs whose clock is unusable (csail: 6 significant digits of an epoch time; campus: all
    // 0) get t = record index * this period, the records being the laser and odometry lines.
    double synthetic_period_s = 0.1;
    // Equal timestamps (6 significant digits repeat) are spread by this step in record order.
    double tie_step_s = 1e-6;
    // A timed log of the same run to borrow the clock from (carmen_clock.hpp, `--clock-from`),
    // for a log whose own clock is unusable; it replaces the synthetic one.
    const CarmenLog* clock_from = nullptr;
};

struct ReferencePose {  // the log's corrected (FLASER) or graph (ROBOTLASER1) pose for a scan
    double t = 0.0;
    Pose2 pose;
};

struct CarmenRecording {
    RecordingMetadata metadata;  // metadata.unknown_json holds the "carmen" key
    std::vector<GantrySample> gantry;
    ScanTable scans;                             // integer cm, 0 = no return
    std::vector<ReferencePose> reference_poses;  // one per scan, same times
    std::size_t no_return_beams = 0;
    std::optional<ClockAnchors> clock;  // the borrowed clock, when options.clock_from was given
};

// Throws sistr::Error when the log has no laser record, its lasers disagree on the beam layout,
// it has fewer than two poses for gantry.csv, or options.clock_from is given for a log with a
// clock or cannot give it one (MatchClockAnchors).
CarmenRecording ConvertCarmenLog(const CarmenLog& log, const CarmenImportOptions& options = {});

// Writes recording.json, gantry.csv, scans.csv and carmen_poses.csv into `dir`, which must not
// exist or be empty: they are written into a sibling directory renamed to `dir` at the end, so
// on any error `dir` is as it was.
void WriteCarmenRecording(const CarmenRecording& recording, const std::filesystem::path& dir);

}  // namespace sistr::recording
