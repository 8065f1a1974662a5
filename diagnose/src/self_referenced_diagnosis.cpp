#include "self_referenced_diagnosis.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "delta_bic.hpp"
#include "printf_text.hpp"
#include "sistr/core/error.hpp"
#include "sistr/diagnose/odometry_calibration.hpp"

namespace sistr::diagnose {
namespace {

// An effect whose estimate is within this many standard errors of zero is not shown by the
// recording, whatever its BIC says.
constexpr double kSignificance = 3.0;

ModelFit FitOf(const MotionFit& m) {
    ModelFit f;
    f.has_scans = false;
    f.gantry.n = m.pairs;
    f.gantry.rms_m = m.rms_translation_m;
    f.gantry.nll_per_sample = m.pairs ? m.nll / static_cast<double>(m.pairs) : 0.0;
    return f;
}

}  // namespace

Diagnosis DiagnoseAgainstOwnMap(const recording::Recording& recording,
                                const DiagnoseOptions& options) {
    const auto log = [&](const std::string& line) {
        if (options.log) options.log(line);
    };
    Diagnosis d;
    const RecordingCalibration fits = CalibrateRecording(recording, log);
    d.timings.push_back({"reference: consistent map", fits.map_s});
    d.timings.push_back({"calibrate against odometry", fits.fit_s});
    const OdometryCalibration& none = fits.none;
    const OdometryCalibration& latency = fits.latency;
    const OdometryCalibration& yaw = fits.mount_yaw;
    const OdometryCalibration& both = fits.both;

    // The fits share the sds of the fit with both terms (odometry_calibration.cpp): NLLs compare.
    d.baseline = FitOf(none.before);
    d.regions.push_back({Channel::kGantry, recording.scans.t.front(), recording.scans.t.back(),
                         std::nullopt, std::nullopt, std::nullopt,
                         PrintfText("the odometry's motion between consecutive scans against the "
                                    "scans' own map: %.1f mm and %.2f deg rms",
                                    1e3 * none.before.rms_translation_m,
                                    none.before.rms_heading_rad * 180 / std::numbers::pi)});
    const double log_n = std::log(3.0 * static_cast<double>(none.before.pairs));
    const auto named_latency = [&](const OdometryCalibration& fit,
                                   const OdometryCalibration& from) {
        DiagnosedEffect e;
        e.params = PoseLatencyParams{fit.latency_s};
        e.stderr_["latency_s"] = fit.latency_se_s;
        e.region = 0;
        e.delta_bic = DeltaBic(fit.after.nll - from.after.nll, 1, log_n);
        e.after = FitOf(fit.after);
        e.explanation =
            PrintfText("The scans are stamped %.0f ms ", 1e3 * std::abs(fit.latency_s)) +
            (fit.latency_s >= 0 ? "after" : "before") +
            PrintfText(
                " they were taken by the odometry's clock (standard error %.1f ms), found from "
                "the recording's own map of its scans, without a scene: a lab can check how "
                "the laser's and the odometry's messages are time-stamped",
                1e3 * fit.latency_se_s);
        return e;
    };
    const auto named_yaw = [&](const OdometryCalibration& fit, const OdometryCalibration& from) {
        DiagnosedEffect e;
        e.params = MountMisalignmentParams{0.0, 0.0, fit.mount_yaw_rad};
        e.stderr_["roll"] = std::nan("");
        e.stderr_["pitch"] = std::nan("");
        e.stderr_["yaw"] = fit.mount_yaw_se_rad;
        e.region = 0;
        e.delta_bic = DeltaBic(fit.after.nll - from.after.nll, 1, log_n);
        e.after = FitOf(fit.after);
        e.explanation = PrintfText(
            "The laser is turned %.2f deg about its vertical axis from the declared mount "
            "(standard error %.2f deg): the scans' motion runs at that angle to the "
            "odometry's; roll and pitch are not observable in a level scan plane",
            fit.mount_yaw_rad * 180 / std::numbers::pi,
            fit.mount_yaw_se_rad * 180 / std::numbers::pi);
        return e;
    };
    const bool latency_shown = std::abs(latency.latency_s) >= kSignificance * latency.latency_se_s;
    const bool yaw_shown = std::abs(yaw.mount_yaw_rad) >= kSignificance * yaw.mount_yaw_se_rad;
    const double bic_latency = DeltaBic(latency.after.nll - none.after.nll, 1, log_n);
    const double bic_yaw = DeltaBic(yaw.after.nll - none.after.nll, 1, log_n);
    const bool latency_first =
        latency_shown && bic_latency < 0 && (!yaw_shown || bic_latency <= bic_yaw);
    const bool yaw_first = !latency_first && yaw_shown && bic_yaw < 0;
    if (latency_first || yaw_first) {
        d.effects.push_back(latency_first ? named_latency(latency, none) : named_yaw(yaw, none));
        const OdometryCalibration& first = latency_first ? latency : yaw;
        const bool second_shown =
            latency_first ? std::abs(both.mount_yaw_rad) >= kSignificance * both.mount_yaw_se_rad
                          : std::abs(both.latency_s) >= kSignificance * both.latency_se_s;
        if (second_shown && DeltaBic(both.after.nll - first.after.nll, 1, log_n) < 0)
            d.effects.push_back(latency_first ? named_yaw(both, first)
                                              : named_latency(both, first));
    }
    if (!latency_shown)
        log(PrintfText("  pose_latency not named: %+.1f ms is within %.0f standard errors of 0",
                       1e3 * latency.latency_s, kSignificance));
    if (!yaw_shown)
        log(PrintfText(
            "  mount_misalignment not named: yaw %+.3f deg is within %.0f standard errors "
            "of 0",
            yaw.mount_yaw_rad * 180 / std::numbers::pi, kSignificance));
    d.mismatch = !d.effects.empty();
    return d;
}

}  // namespace sistr::diagnose
