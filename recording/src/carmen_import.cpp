#include "sistr/recording/carmen_import.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>

#include "sistr/core/error.hpp"
#include "sistr/recording/csv_fields.hpp"
#include "sistr/recording/csv_writer.hpp"
#include "sistr/recording/gantry_csv.hpp"

namespace sistr::recording {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kRangeEpsilonM = 1e-6;  // ranges are printed to 1 cm; r * 100 is x.4999999...

struct Clock {
    bool synthetic = false;
    const ClockAnchors* anchors = nullptr;  // the borrowed clock (replaces the synthetic one)
    double origin_s = 0.0;                  // raw (or anchored) ipc_timestamp of t = 0
};

// Sorts one stream by time (stable: record order breaks ties), then spreads equal times by
// tie_step_s so they strictly increase. Returns the record order; `t` is rewritten in it.
// `reordered` counts the records earlier than one before them in the file.
std::vector<std::size_t> OrderStream(std::vector<double>& t, double tie_step_s,
                                     std::size_t& reordered, std::size_t& ties) {
    std::vector<std::size_t> order(t.size());
    double latest = -INFINITY;
    for (std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
        if (t[i] < latest) ++reordered;
        latest = std::max(latest, t[i]);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&t](std::size_t a, std::size_t b) { return t[a] < t[b]; });
    std::vector<double> sorted(t.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
        sorted[i] = t[order[i]];
        if (i > 0 && !(sorted[i] > sorted[i - 1])) {
            sorted[i] = sorted[i - 1] + tie_step_s;
            ++ties;
        }
    }
    t = std::move(sorted);
    return order;
}

Clock ChooseClock(const CarmenLog& log, const CarmenImportOptions& options,
                  std::optional<ClockAnchors>& borrowed) {
    std::set<double> distinct;
    double origin = log.lasers.front().ipc_timestamp_s;
    for (const CarmenLaser& l : log.lasers) {
        distinct.insert(l.ipc_timestamp_s);
        origin = std::min(origin, l.ipc_timestamp_s);
    }
    for (const CarmenOdometry& o : log.odometry) origin = std::min(origin, o.ipc_timestamp_s);
    // Half the scans sharing a timestamp means the clock is not a clock (csail prints
    // 1.13486e+09 for every line, campus 0).
    const bool usable = 2 * distinct.size() >= log.lasers.size() && *distinct.rbegin() != 0.0;
    if (options.clock_from != nullptr && usable) {
        throw Error(log.file + ": has its own clock (" + std::to_string(distinct.size()) +
                    " distinct scan timestamps); a clock from " + options.clock_from->file +
                    " is for a log without one");
    }
    if (options.clock_from != nullptr) {
        borrowed = MatchClockAnchors(log, *options.clock_from);
        // Record 0 is the first kept record: the anchored times increase with the record index.
        return {false, &*borrowed, borrowed->IpcTime(0)};
    }
    if (!usable) return {true, nullptr, 0.0};
    return {false, nullptr, origin};
}

double Time(const Clock& clock, double ipc_timestamp_s, std::size_t record, double period_s) {
    if (clock.synthetic) return static_cast<double>(record) * period_s;
    const double ipc = clock.anchors ? clock.anchors->IpcTime(record) : ipc_timestamp_s;
    // The logs print at most microseconds: rounding to them drops the subtraction's noise.
    return std::round((ipc - clock.origin_s) * 1e6) / 1e6;
}

// An LMS resolution (0.25, 0.5, 1 deg) printed to 6 decimals in radians, snapped back to it.
double SnapResolutionDeg(double res_rad) {
    const double deg = res_rad * 180.0 / std::numbers::pi;
    const double quarter = std::round(deg * 4.0) / 4.0;
    return std::abs(deg - quarter) < 1e-3 ? quarter : deg;
}

SensorInfo Sensor(const CarmenLaser& first, double clip_m, double& mount_yaw_rad) {
    const int n = static_cast<int>(first.ranges_m.size());
    SensorInfo sensor;
    sensor.model = "LMS2xx";
    sensor.units = RangeUnit::kCentimetre;
    sensor.max_range_m = clip_m > 0.0 ? clip_m : kCarmenMaxRangeM;
    sensor.res_deg = SnapResolutionDeg(first.res_rad);
    sensor.fov_deg = (n - 1) * sensor.res_deg;
    const double start = std::abs(first.start_angle_rad + std::numbers::pi / 2.0) < 1e-5
                             ? -std::numbers::pi / 2.0
                             : first.start_angle_rad;
    // Recording beam i lies at -fov/2 + i * res in S; CARMEN's at start + i * res (docs/carmen.md).
    mount_yaw_rad = start + sensor.fov_deg / 2.0 * std::numbers::pi / 180.0;
    return sensor;
}

// ACES was clipped: no LMS code anywhere, and its largest range is a whole number of metres
// (50.00) that at least 0.1 % of the readings hold.
double DetectClip(const CarmenLog& log) {
    double max_m = 0.0;
    std::size_t at_max = 0, total = 0;
    for (const CarmenLaser& l : log.lasers) {
        for (double r : l.ranges_m) {
            ++total;
            if (r >= kCarmenFirstCodeM - 0.005) return 0.0;
            if (r > max_m) {
                max_m = r;
                at_max = 0;
            }
            if (r == max_m) ++at_max;
        }
    }
    return max_m == std::round(max_m) && 1000 * at_max >= total ? max_m : 0.0;
}

std::int32_t RangeCm(double r_m, double clip_m, std::size_t& no_return) {
    if (r_m >= kCarmenFirstCodeM - 0.005 || (clip_m > 0.0 && r_m >= clip_m - 0.005) || r_m <= 0.0) {
        ++no_return;
        return 0;
    }
    return static_cast<std::int32_t>(std::floor(r_m * 100.0 + 0.5 + kRangeEpsilonM));
}

Pose PlanarPose(const Pose2& p) { return Pose::FromXyzRpy(p.x, p.y, 0.0, 0.0, 0.0, p.theta); }

void CheckLayout(const CarmenLog& log) {
    const CarmenLaser& first = log.lasers.front();
    for (const CarmenLaser& l : log.lasers) {
        if (l.kind != first.kind || l.ranges_m.size() != first.ranges_m.size() ||
            std::abs(l.start_angle_rad - first.start_angle_rad) > 1e-9 ||
            std::abs(l.res_rad - first.res_rad) > 1e-9) {
            throw Error(log.file + " line " + std::to_string(l.line) +
                        ": the laser's beam layout differs from line " +
                        std::to_string(first.line) + "'s; a recording has one sensor");
        }
    }
}

}  // namespace

CarmenRecording ConvertCarmenLog(const CarmenLog& log, const CarmenImportOptions& options) {
    if (log.lasers.empty()) throw Error(log.file + ": no FLASER or ROBOTLASER1 record");
    CheckLayout(log);
    const CarmenLaser& first = log.lasers.front();
    const bool flaser = first.kind == CarmenLaserKind::kFlaser;
    CarmenRecording out;
    const Clock clock = ChooseClock(log, options, out.clock);
    const double clip_m = DetectClip(log);
    double mount_yaw = 0.0;
    out.metadata.sensor = Sensor(first, clip_m, mount_yaw);
    // ROBOTLASER1 states the laser pose beside the robot's: their offset is the mount.
    const Pose2 lp = first.laser_pose, rp = first.robot_pose;
    const double c = std::cos(rp.theta), s = std::sin(rp.theta);
    const double mount_x = flaser ? 0.0 : c * (lp.x - rp.x) + s * (lp.y - rp.y);
    const double mount_y = flaser ? 0.0 : -s * (lp.x - rp.x) + c * (lp.y - rp.y);
    out.metadata.sensor.mount = Pose::FromXyzRpy(mount_x, mount_y, 0.0, 0.0, 0.0, mount_yaw);

    std::vector<double> scan_t;
    for (const CarmenLaser& l : log.lasers) {
        scan_t.push_back(Time(clock, l.ipc_timestamp_s, l.record, options.synthetic_period_s));
    }
    std::size_t scans_reordered = 0, scan_ties = 0;
    const auto scan_order = OrderStream(scan_t, options.tie_step_s, scans_reordered, scan_ties);
    out.scans.beams = static_cast<int>(first.ranges_m.size());
    for (std::size_t i = 0; i < scan_order.size(); ++i) {
        const CarmenLaser& l = log.lasers[scan_order[i]];
        out.scans.t.push_back(scan_t[i]);
        for (double r : l.ranges_m)
            out.scans.ranges.push_back(RangeCm(r, clip_m, out.no_return_beams));
        out.reference_poses.push_back({scan_t[i], flaser ? l.laser_pose : l.robot_pose});
        if (!flaser)
            out.gantry.push_back({scan_t[i], PlanarPose(l.robot_pose), PlanarPose(l.robot_pose)});
    }
    std::size_t odometry_reordered = 0, odometry_ties = 0;
    if (flaser) {
        std::vector<double> odometry_t;
        for (const CarmenOdometry& o : log.odometry) {
            odometry_t.push_back(
                Time(clock, o.ipc_timestamp_s, o.record, options.synthetic_period_s));
        }
        const auto order =
            OrderStream(odometry_t, options.tie_step_s, odometry_reordered, odometry_ties);
        for (std::size_t i = 0; i < order.size(); ++i) {
            const Pose pose = PlanarPose(log.odometry[order[i]].pose);
            out.gantry.push_back({odometry_t[i], pose, pose});
        }
    }
    if (out.gantry.size() < 2) throw Error(log.file + ": fewer than two poses for gantry.csv");

    const std::string name = std::filesystem::path(log.file).filename().string();
    out.metadata.name = name.substr(0, name.find('.'));
    out.metadata.notes = "Imported from the CARMEN log " + name + " by sistr import-carmen.";
    Json carmen;
    carmen["source"] = name;
    carmen["laser_record"] = flaser ? "FLASER" : "ROBOTLASER1";
    carmen["scans"] = log.lasers.size();
    carmen["odometry_records"] = log.odometry.size();
    carmen["gfs2log_artefacts_dropped"] = log.gfs2log_artefacts;
    carmen["skipped_records"] = log.skipped;
    if (clock.anchors) {
        carmen["time_source"] =
            "anchored: the ipc_timestamp of the identical scans of clock_from, linear in record "
            "index between them, minus clock_origin_s";
        carmen["clock_from"] = clock.anchors->source;
        carmen["clock_anchors"] = clock.anchors->anchors.size();
        carmen["clock_anchors_ambiguous"] = clock.anchors->ambiguous;
        carmen["clock_seconds_per_record"] = clock.anchors->SecondsPerRecord();
    } else {
        carmen["time_source"] = clock.synthetic ? "synthetic: record index * synthetic_period_s"
                                                : "ipc_timestamp - clock_origin_s";
    }
    if (clock.synthetic)
        carmen["synthetic_period_s"] = options.synthetic_period_s;
    else
        carmen["clock_origin_s"] = clock.origin_s;
    carmen["order"] = "each stream stably sorted by time; equal times spread by tie_step_s";
    carmen["tie_step_s"] = options.tie_step_s;
    carmen["scans_reordered"] = scans_reordered;
    carmen["scan_ties_spread"] = scan_ties;
    carmen["odometry_reordered"] = odometry_reordered;
    carmen["odometry_ties_spread"] = odometry_ties;
    carmen["gantry_source"] = flaser ? "ODOM lines: raw odometry"
                                     : "robot_x robot_y robot_theta of each scan: graph poses";
    carmen["reference_poses"] = flaser ? "carmen_poses.csv: FLASER x y theta, corrected by GMapping"
                                       : "carmen_poses.csv: robot pose of each scan (VERTEX2)";
    carmen["beam_bearing"] =
        "CARMEN beam i at start_angle_rad + i * res from the laser's x axis; the recording's at "
        "-fov/2 + i * res in S; mount yaw = start_angle_rad + fov/2 lands one on the other";
    carmen["mount_xyz"] = flaser ? "0: FLASER poses are the laser's"
                                 : "laser pose in the robot frame, from the first scan";
    carmen["start_angle_rad"] = first.start_angle_rad;
    carmen["mount_yaw_rad"] = mount_yaw;
    carmen["no_return"] = "ranges >= 81.83 m (LMS2xx codes 8183..8191) and, if clipped, >= clip_m";
    carmen["clip_m"] = clip_m > 0.0 ? Json(clip_m) : Json(nullptr);
    carmen["no_return_beams"] = out.no_return_beams;
    out.metadata.unknown_json = Json{{"carmen", carmen}}.dump();
    return out;
}

void WriteCarmenRecording(const CarmenRecording& recording, const std::filesystem::path& dir) {
    namespace fs = std::filesystem;
    if (fs::exists(dir) && !(fs::is_directory(dir) && fs::is_empty(dir))) {
        throw Error(dir.string() + ": exists and is not an empty directory; nothing written");
    }
    fs::path partial = dir;
    partial += ".import-partial";
    fs::remove_all(partial);
    fs::create_directories(partial);
    try {
        WriteRecordingMetadata(partial, recording.metadata);
        GantryCsvWriter gantry(partial / "gantry.csv");
        for (const GantrySample& sample : recording.gantry) gantry.Append(sample);
        gantry.Flush();
        ScansCsvWriter scans(partial / "scans.csv", recording.scans.beams);
        for (std::size_t i = 0; i < recording.scans.Scans(); ++i) {
            scans.Append(recording.scans.t[i], recording.scans.Row(i));
        }
        scans.Flush();
        CsvWriter poses(partial / "carmen_poses.csv", "t,x,y,theta");
        for (const ReferencePose& p : recording.reference_poses)
            poses.Write(
                CsvRow().Number(p.t).Number(p.pose.x).Number(p.pose.y).Number(p.pose.theta));
        poses.Close();
    } catch (...) {
        fs::remove_all(partial);
        throw;
    }
    fs::rename(partial, dir);
}

}  // namespace sistr::recording
