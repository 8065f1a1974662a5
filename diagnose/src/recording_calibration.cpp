// CalibrateRecording (odometry_calibration.hpp): the consistent map as the reference, made again
// with the estimates applied until they settle, then the fits by terms on the last map.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "printf_text.hpp"
#include "sistr/core/error.hpp"
#include "sistr/diagnose/odometry_calibration.hpp"
#include "sistr/mapping/mapping_recording.hpp"
#include "sistr/mapping/mapping_run.hpp"

namespace sistr::diagnose {
namespace {

using Clock = std::chrono::steady_clock;
constexpr int kMaxMapRounds = 3;

double Seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

double Degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// The consistent map of the recording with its scans re-stamped by -latency_s and its mount
// turned by yaw_rad; the carriage poses given back put each scan's sensor where the map has it
// through the DECLARED mount, so that the calibration reads them as the recording states it.
std::vector<Pose> MapCarriagePoses(const recording::Recording& recording, double latency_s,
                                   double yaw_rad) {
    recording::Recording corrected = recording;
    for (double& t : corrected.scans.t) t -= latency_s;
    const Eigen::Isometry3d declared = recording.metadata.sensor.mount.Transform();
    Eigen::Isometry3d turned = declared;
    turned.linear() =
        declared.linear() * Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    corrected.metadata.sensor.mount = Pose::FromTransform(turned);
    const mapping::RecordingMappingInput source = mapping::MappingInputFromRecording(corrected);
    const mapping::MappingResult map =
        mapping::AlignScans(source.input, mapping::ConfigFor(mapping::MappingDof::kPlanar, {}));
    std::vector<Pose> carriage;
    carriage.reserve(map.poses.size());
    const Eigen::Isometry3d back = turned * declared.inverse();
    for (const Pose& pose : map.poses)
        carriage.push_back(Pose::FromTransform(pose.Transform() * back));
    return carriage;
}

}  // namespace

RecordingCalibration CalibrateRecording(const recording::Recording& recording,
                                        const std::function<void(const std::string&)>& log) {
    const auto say = [&](const std::string& line) {
        if (log) log(line);
    };
    const std::string where =
        (recording.dir / "recording.json").string() + ": field 'scene': missing";
    if (!recording.has_scans || recording.scans.t.empty())
        throw Error(where +
                    ", and the recording has no scans: nothing to diagnose the laser against");
    if (mapping::MappingInputFromRecording(recording).dof != mapping::MappingDof::kPlanar)
        throw Error(where +
                    "; without a scene diagnose compares the odometry with the recording's own "
                    "planar map, but this scan plane or carriage is not level (a rig's 6-DOF "
                    "scans need the scene to predict their ranges)");
    // The map's eq. 2 reads the odometry at the scans' stamps through the declared mount, so a
    // latency or a turned mount pulls the map a little towards itself, and the estimate falls
    // short (ACES, 20 ms concealed: 12 ms found on the first map, 20 ms on the second). The map
    // is made again with the estimates applied until they move by less than half a standard
    // error.
    RecordingCalibration c;
    const auto map_start = Clock::now();
    OdometryCalibrationInput input;
    input.scan_t = recording.scans.t;
    input.odometry = recording.gantry;
    input.mount = recording.metadata.sensor.mount;
    double latency_s = 0.0, yaw_rad = 0.0;
    for (int round = 0; round < kMaxMapRounds; ++round) {
        input.carriage = MapCarriagePoses(recording, latency_s, yaw_rad);
        c.map_rounds = round + 1;
        const OdometryCalibration estimate = CalibrateAgainstOdometry(input);
        const bool settled =
            std::abs(estimate.latency_s - latency_s) < 0.5 * estimate.latency_se_s &&
            std::abs(estimate.mount_yaw_rad - yaw_rad) < 0.5 * estimate.mount_yaw_se_rad;
        say(PrintfText("  map %.0f: latency %+.1f ms", round + 1.0, 1e3 * estimate.latency_s) +
            PrintfText(", mount yaw %+.3f deg", Degrees(estimate.mount_yaw_rad)));
        latency_s = estimate.latency_s;
        yaw_rad = estimate.mount_yaw_rad;
        if (settled) break;
    }
    c.map_s = Seconds(map_start);
    const auto fit_start = Clock::now();
    c.none = CalibrateAgainstOdometry(input, {false, false});
    c.latency = CalibrateAgainstOdometry(input, {true, false});
    c.mount_yaw = CalibrateAgainstOdometry(input, {false, true});
    c.both = CalibrateAgainstOdometry(input, {true, true});
    c.fit_s = Seconds(fit_start);
    say(PrintfText("  latency %+.1f ms (se %.1f ms)", 1e3 * c.both.latency_s,
                   1e3 * c.both.latency_se_s) +
        PrintfText(", mount yaw %+.3f deg (se %.3f deg)", Degrees(c.both.mount_yaw_rad),
                   Degrees(c.both.mount_yaw_se_rad)) +
        PrintfText(" over %.0f pairs; the odometry against the map %.1f mm",
                   double(c.both.after.pairs), 1e3 * c.both.before.rms_translation_m) +
        PrintfText(" -> %.1f mm rms", 1e3 * c.both.after.rms_translation_m));
    return c;
}

}  // namespace sistr::diagnose
