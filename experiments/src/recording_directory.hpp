#pragma once
// The recording directory a run writes (spec section 3): recording.json, gantry.csv, the
// scene, plus the experiment file and, for flights, the aircraft's track (aircraft.csv).
#include <filesystem>
#include <memory>
#include <string>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/experiments/planned_run.hpp"
#include "sistr/experiments/run_experiment.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/recorder_lock.hpp"
#include "sistr/recording/recording_metadata.hpp"

namespace sistr::experiments {

class RecordingDirectory {
  public:
    // Creates DIR, locks DIR/recorder.lock for as long as it records (a reader tells a dead
    // recorder's "running" from a live one by it: sistr/recording/recorder_lock.hpp) and writes
    // recording.json with run.status "running", the scene (the experiment's, validated, or the
    // floor alone) and a copy of the experiment file.
    RecordingDirectory(const std::filesystem::path& dir, const Experiment& experiment,
                       const std::string& rig_description);

    void WriteAircraftTrack(const Trajectory& track, const Experiment& experiment);
    // Appends one sample; pushes rows to disk at least every `flush_every` samples.
    void Append(const GantrySample& sample);
    // Flushes and records the final status ("completed", "connection_lost", ...) and message,
    // and who stopped the run (`stopped_by`, "" : not recorded); then removes recorder.lock.
    void Finish(std::string_view status, const std::string& message, std::size_t cycles,
                const SensorSummary& sensor, const PlannedRun& plan,
                const std::string& stopped_by = "");

    const std::filesystem::path& Dir() const { return dir_; }

  private:
    std::filesystem::path dir_;
    std::unique_ptr<recording::RecorderLock> lock_;
    recording::RecordingMetadata metadata_;
    std::string run_json_;  // the "run" object, without status
    std::unique_ptr<recording::GantryCsvWriter> gantry_;
};

}  // namespace sistr::experiments
