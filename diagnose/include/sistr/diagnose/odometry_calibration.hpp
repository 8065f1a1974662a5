#pragma once
// The laser's time offset against the odometry and its mount yaw, for a recording without a
// scene (issue 22: the public LMS logs): the reference is the recording itself, the consistent
// map of its scans (sistr::mapping), whose sensor poses S_k the scans fix to millimetres where
// the odometry drifts by metres. Between consecutive scans k, k+1 (stamps s_k, s_k+1) the scans'
// relative sensor motion S_k^-1 S_k+1 is compared with the odometry's, planar (x, y, heading):
//   predicted = (O(s_k - tau) M(delta))^-1 O(s_k+1 - tau) M(delta),
// O the odometry interpolated in time, M(delta) the declared mount turned by delta about its
// z axis (spec section 6: true mount = declared * R(0, 0, delta)), tau the latency (spec: scan
// stamp = true time of the scan + tau). A latency shows where the odometry's velocity changes
// between the two ends of a pair (a steady motion is the same motion shifted); a mount yaw turns
// the direction of every translation. Fitted by Ceres (Cauchy loss: odometry slips), each
// component's sd taken robustly from the residuals; the standard errors come from a
// delete-one-block jackknife over contiguous blocks of pairs (the odometry's errors are
// correlated in time, which an inverse Hessian would ignore). Seconds, radians, metres.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/core/pose.hpp"
#include "sistr/recording/recording.hpp"

namespace sistr::diagnose {

struct OdometryCalibrationInput {
    std::vector<double> scan_t;          // stamps, s, increasing
    std::vector<Pose> carriage;          // the map's carriage pose per scan (W)
    std::vector<GantrySample> odometry;  // enc_* per sample (CARMEN: raw odometry)
    Pose mount;                          // declared, carriage <- sensor
    double max_pair_gap_s = 10.0;        // longer gaps between scans make no pair
};

// Which terms the fit has (the rest held at 0).
struct OdometryCalibrationTerms {
    bool latency = true;
    bool mount_yaw = true;
};

// The fit's residuals summarised: per pair, the translation error (m) and the heading error.
struct MotionFit {
    std::size_t pairs = 0;
    double rms_translation_m = 0.0;
    double rms_heading_rad = 0.0;
    double nll = 0.0;  // sum over pairs of the Cauchy loss of the normalised residuals (with sds)
};

struct OdometryCalibration {
    double latency_s = 0.0, latency_se_s = 0.0;
    double mount_yaw_rad = 0.0, mount_yaw_se_rad = 0.0;
    double sd_translation_m = 0.0, sd_heading_rad = 0.0;  // robust, per pair
    MotionFit before;  // latency 0, mount as declared, the same sds
    MotionFit after;
    std::size_t blocks = 0;  // of the jackknife
};

// Throws sistr::Error when there are fewer than 20 pairs, the odometry has under two samples, or
// the sizes of scan_t and carriage differ.
OdometryCalibration CalibrateAgainstOdometry(const OdometryCalibrationInput& input,
                                             const OdometryCalibrationTerms& terms = {});

// The whole estimate on a recording without a scene: its consistent map (planar defaults of
// sistr::mapping) made, the calibration fitted, the map made again with the estimates applied
// (scans re-stamped, mount turned) until they move by less than half a standard error (at most
// three maps), then the fits by terms on the last map, with the declared mount and the stamps
// as recorded. `log` gets a line per map and the estimates. Throws sistr::Error naming the
// recording when it has no scans or is not planar (mapping_recording.hpp), and as
// CalibrateAgainstOdometry.
struct RecordingCalibration {
    OdometryCalibration none, latency, mount_yaw, both;  // by the terms fitted
    int map_rounds = 0;
    double map_s = 0.0, fit_s = 0.0;  // wall time
};
RecordingCalibration CalibrateRecording(const recording::Recording& recording,
                                        const std::function<void(const std::string&)>& log = {});

}  // namespace sistr::diagnose
