#pragma once
// Runs an experiment end to end: plan and check before any motion, start the built-in gantry
// emulator unless a real rig is configured, play the setpoints through the gantry controller,
// and write the recording directory of the recording format as the samples arrive.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <span>
#include <string>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/experiments/planned_run.hpp"
#include "sistr/rig/gantry_controller.hpp"
#include "sistr/sensor/lms_output_mode.hpp"

namespace sistr::experiments {

// One scan as the logger recorded it, with the link's counters so far: what an observer of the
// run (the operator's console) is handed.
struct LiveScan {
    double t_s = 0.0;                      // on the run's clock
    std::span<const std::int32_t> ranges;  // recording units (scans.csv), 0 = no return
    std::uint64_t scans = 0;               // recorded so far, this one included
    std::uint64_t crc_failures = 0;
    std::uint64_t dropped_scans = 0;  // gaps in the unit's scan counter
    std::uint64_t garbage_bytes = 0;
};

struct RunOptions {
    std::filesystem::path out_dir;     // the recording directory (created)
    std::filesystem::path store_file;  // the native store to record into too ("" : none)
    const std::atomic<bool>* stop_requested = nullptr;  // e.g. set by SIGINT
    std::function<void(const std::string&)> log;        // progress lines for the operator
    // Called after every gantry cycle with the run time done and the run's length (s).
    std::function<void(double done_s, double total_s)> progress;
    // Called after every gantry cycle with its sample and the run's length (s), on the loop's
    // thread: it must not wait (the console hands it on through a queue that never blocks).
    std::function<void(const GantrySample& sample, double total_s)> observe;
    // Called with every recorded scan on the sensor's logging thread: it must not wait either.
    std::function<void(const LiveScan& scan)> observe_scan;
    // Called once the run is planned and checked, before anything moves.
    std::function<void(const PlannedRun& plan)> planned;
    // Set true to assert the drives' e-stop (the console's E-stop): the run ends
    // emergency_stop, and stopped_by is asked as for a requested stop.
    const std::atomic<bool>* estop_requested = nullptr;
    // Asked once when the run was stopped on request: who asked ("operator" for the console's
    // Stop), written as recording.json's run.stopped_by; "" writes nothing.
    std::function<std::string()> stopped_by;
};

// What the LMS200 side of a run did.
struct SensorSummary {
    std::string unit;  // "built-in LMS200 emulator on tcp 127.0.0.1:P", "/dev/ttyUSB0"
    std::string type;  // the unit's type string ("LMS200;30106")
    std::uint64_t scans_recorded = 0;
    std::uint64_t crc_failures = 0;
    std::uint64_t dropped_scans =
        0;  // gaps in the unit's scan counter (busy line or lost telegrams)
    std::uint64_t garbage_bytes = 0;
    std::string problem;       // "" when the sensor side ended cleanly
    sensor::LmsOutput output;  // the measured-value mode the scans were taken in
    // The measuring mode the unit logged in (configuration block D, read back after the
    // handshake): how many range bits its values had, so the longest range it could report.
    std::uint8_t measuring_mode = 0x00;
};

struct RunResult {
    PlannedRun plan;
    rig::RunOutcome outcome;
    std::filesystem::path recording_dir;
    std::string rig_description;  // "built-in emulator on 127.0.0.1:40123" or "rig at host:port"
    SensorSummary sensor;
    std::int64_t store_run_id = 0;  // the run's id in the native store (0: not stored)
    std::string store_problem;      // "" unless the store failed during the run
    std::string recording_problem;  // "" unless recording.json could not be finished
    std::string stopped_by;         // who asked for the stop (RunOptions::stopped_by), or ""

    bool Complete() const {
        return outcome.status == rig::RunStatus::kCompleted && recording_problem.empty();
    }
};

// Throws sistr::Error before any motion when the plan cannot be flown (listing every place),
// or when the output directory cannot be written. A run that starts always leaves a valid
// recording of every sample received, with its status in recording.json ("run.status").
RunResult RunExperiment(const Experiment& experiment, const RunOptions& options);

}  // namespace sistr::experiments
