#include "sistr/experiments/run_experiment.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "recording_directory.hpp"
#include "sensor_session.hpp"
#include "sistr/core/error.hpp"
#include "sistr/rig/drive_emulator_server.hpp"
#include "sistr/rig/move_planner.hpp"
#include "store_recorder.hpp"
#include "true_pose_history.hpp"

namespace sistr::experiments {
namespace {

std::string DescribeViolations(const std::vector<rig::LimitViolation>& violations) {
    std::string text;
    for (const rig::LimitViolation& v : violations) {
        if (!v.clipped) text += "\n  " + v.Describe();
    }
    return text;
}

// Largest difference between two poses, in metres or radians on any axis.
double LargestAxisDifference(const Pose& a, const Pose& b) {
    double worst = 0.0;
    for (int i = 0; i < kAxisCount; ++i)
        worst = std::max(worst, std::abs(a.values[i] - b.values[i]));
    return worst;
}

// A real rig starts wherever it was left: bring it to the run's first pose first (not recorded).
// Throws sistr::Error when the rig cannot be reached; returns how the move ended otherwise (a
// stop or an e-stop asked for meanwhile ends it as it would end the run).
rig::RunOutcome ApproachStart(rig::GantryController& controller, const Pose& start,
                              const RunOptions& options,
                              const std::function<void(const std::string&)>& log) {
    constexpr double kAtStartTolerance = 0.001;  // m or rad: within the encoder noise
    const Pose here = controller.ReadEncoders();
    if (LargestAxisDifference(here, start) <= kAtStartTolerance) return {};
    const double period_s = 0.01;
    const Trajectory approach = rig::PlanMove(here, start, rig::RigLimits::Sistr(), 0.0, period_s);
    log("moving the carriage to the start pose (" + std::to_string(Duration(approach)) + " s)");
    return controller.Run(
        approach, [](const GantrySample&) {}, options.stop_requested, options.estop_requested);
}

}  // namespace

RunResult RunExperiment(const Experiment& experiment, const RunOptions& options) {
    const auto log = [&](const std::string& line) {
        if (options.log) options.log(line);
    };
    RunResult result;
    result.plan = PlanRun(experiment);
    for (const rig::LimitViolation& v : result.plan.violations) {
        if (v.clipped) log("clipped: " + v.Describe());
    }
    if (!result.plan.Flyable()) {
        throw Error(experiment.file.string() +
                    ": the trajectory cannot be flown (nothing moved;"
                    " set `clip: true` to clip it to the rig):" +
                    DescribeViolations(result.plan.violations));
    }
    if (options.planned) options.planned(result.plan);

    // The built-in emulator, unless the experiment names a real rig; it tells the simulated
    // sensor where the carriage really is.
    TruePoseHistory true_poses;
    std::unique_ptr<rig::DriveEmulatorServer> emulator;
    rig::RigEndpoint endpoint;
    if (experiment.rig.endpoint) {
        endpoint = *experiment.rig.endpoint;
        result.rig_description = "rig at " + endpoint.host + ":" + std::to_string(endpoint.port);
    } else {
        rig::DriveEmulatorConfig config;
        config.seed = experiment.seed;
        config.watchdog_s = experiment.rig.controller.watchdog_s;
        config.home = result.plan.setpoints.front().pose;
        config.on_stepped_cycle = [&true_poses](double t, const Pose& pose) {
            true_poses.Record(t, pose);
        };
        emulator = std::make_unique<rig::DriveEmulatorServer>(config);
        emulator->Start();
        endpoint.port = emulator->Port();
        result.rig_description = "built-in emulator on 127.0.0.1:" + std::to_string(endpoint.port);
    }
    log("rig: " + result.rig_description);

    rig::GantryController controller(endpoint, experiment.rig.controller);
    if (experiment.rig.endpoint) {
        rig::RunOutcome approach;
        try {
            approach = ApproachStart(controller, result.plan.setpoints.front().pose, options, log);
        } catch (const Error& e) {
            // The rig could not be reached: nothing was recorded, say so plainly.
            result.outcome = {rig::RunStatus::kConnectionFailed, e.what(), 0};
            return result;
        }
        if (approach.status != rig::RunStatus::kCompleted) {
            // Stopped, e-stopped or failed on the way: the status says which; nothing recorded.
            const bool asked = approach.status == rig::RunStatus::kInterrupted ||
                               approach.status == rig::RunStatus::kEmergencyStop;
            result.outcome = {
                approach.status,
                "moving to the start pose failed, nothing recorded: " + approach.message, 0};
            if (asked && options.stopped_by) result.stopped_by = options.stopped_by();
            return result;
        }
    }

    // The LMS200 is initialised before anything is recorded: a unit that cannot be reached
    // stops the run with nothing written. A real rig with no LMS200 named records the gantry only
    // (the simulated sensor needs the emulator's true poses).
    const SensorLink& link = experiment.sensor_link;
    const bool emulated_sensor =
        link.type == SensorLinkType::kEmulatedTcp || link.type == SensorLinkType::kEmulatedPty;
    std::optional<SensorSession> sensor;
    // However the run leaves (an exception included), the emulated sensor must stop waiting for
    // poses before the session is torn down, or its thread would wait for ever.
    struct CloseOnExit {
        TruePoseHistory& history;
        ~CloseOnExit() { history.Close(); }
    } close_history{true_poses};
    if (!emulator && emulated_sensor && !link.link_given) {
        log("sensor: none for a real rig (name one as sensor.device or sensor.host/port): gantry "
            "only");
    } else {
        sensor.emplace(experiment, result.plan.obscurants, emulator ? &true_poses : nullptr,
                       Duration(result.plan.setpoints), log);
        sensor->Connect();
    }

    RecordingDirectory recording(options.out_dir, experiment, result.rig_description);
    result.recording_dir = recording.Dir();
    if (!result.plan.aircraft_track.empty()) {
        recording.WriteAircraftTrack(result.plan.aircraft_track, experiment);
    }
    std::optional<StoreRecorder> store;
    if (!options.store_file.empty()) {
        store.emplace(options.store_file, recording.Dir());
        result.store_run_id = store->RunId();
        log("store: " + options.store_file.string() + " (run " + std::to_string(store->RunId()) +
            ")");
    }
    if (sensor) {
        SensorSession::ScanSink to_store;
        if (store) {
            to_store = [&store](double t, std::span<const std::int32_t> ranges,
                                std::span<const std::uint8_t> telegram) {
                store->AppendScan(t, ranges, telegram);
            };
        }
        sensor->StartLogging(recording.Dir() / "scans.csv", to_store, options.observe_scan);
    }

    const double total_s = Duration(result.plan.setpoints);
    result.outcome = controller.Run(
        result.plan.setpoints,
        [&](const GantrySample& sample) {
            // Whatever keeps the data failing (disk full, file-size limit) stops the run: the
            // controller then stops the rig and reports where.
            if (sensor) {
                if (const auto failure = sensor->LoggingFailure())
                    throw Error("scans: " + *failure);
            }
            recording.Append(sample);
            if (store) {
                store->AppendGantry(sample);
                if (const std::string problem = store->Problem(); !problem.empty())
                    throw Error("store: " + problem);
            }
            if (options.progress) options.progress(sample.t, total_s);
            if (options.observe) options.observe(sample, total_s);
        },
        options.stop_requested, options.estop_requested);
    true_poses.Close();
    const bool estop_asked = options.estop_requested != nullptr && options.estop_requested->load();
    const bool stopped_on_request =
        result.outcome.status == rig::RunStatus::kInterrupted ||
        (result.outcome.status == rig::RunStatus::kEmergencyStop && estop_asked);
    if (stopped_on_request && options.stopped_by) result.stopped_by = options.stopped_by();
    if (sensor) {
        result.sensor = sensor->Finish();
        // The logger can fail after the motion ended, draining the last scans (a slow simulated
        // unit, a slow machine): scans.csv is as incomplete as when it fails mid-run.
        const auto failure = sensor->LoggingFailure();
        if (failure && result.outcome.status == rig::RunStatus::kCompleted) {
            result.outcome.status = rig::RunStatus::kRecordingFailed;
            result.outcome.message = "recording failed after the motion: scans: " + *failure +
                                     "; the rig had completed its run, " +
                                     std::to_string(result.outcome.cycles) +
                                     " samples were recorded";
        }
    }
    if (!result.sensor.problem.empty()) log("sensor: " + result.sensor.problem);
    try {
        recording.Finish(rig::RunStatusName(result.outcome.status), result.outcome.message,
                         result.outcome.cycles, result.sensor, result.plan, result.stopped_by);
    } catch (const Error& e) {
        // The disk may be full: the store still gets its final status below.
        result.recording_problem = e.what();
        log("recording: " + result.recording_problem);
    }
    if (store) {
        store->Finish(result.plan, std::string(rig::RunStatusName(result.outcome.status)));
        result.store_problem = store->Problem();
        if (!result.store_problem.empty()) log("store: " + result.store_problem);
    }
    return result;
}

}  // namespace sistr::experiments
