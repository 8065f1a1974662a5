#pragma once
// The LMS200 side of a run: the unit (the built-in emulator fed by the measurement model and the
// drives' true poses, or a real one on a serial device or a serial-to-Ethernet converter), the
// logger that initialises it and decodes its stream, and scans.csv, written as scans arrive.
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <thread>

#include "sistr/experiments/experiment.hpp"
#include "sistr/experiments/planned_run.hpp"
#include "sistr/experiments/run_experiment.hpp"
#include "true_pose_history.hpp"

namespace sistr::experiments {

class SensorSession {
  public:
    // `poses`: the drives' true poses (emulated sensor only, else null); the emulated sensor
    // takes no scan after end_t_s. `log` gets progress lines.
    SensorSession(const Experiment& experiment, const std::vector<ObscurantChange>& obscurants,
                  TruePoseHistory* poses, double end_t_s,
                  std::function<void(const std::string&)> log);
    ~SensorSession();
    SensorSession(const SensorSession&) = delete;
    SensorSession& operator=(const SensorSession&) = delete;

    // Starts the unit (if emulated), connects the logger and performs the handshake; throws
    // sistr::Error (nothing has moved yet) when the unit cannot be reached or refuses.
    void Connect();
    // Every recorded scan: its time, ranges (recording units, 0 = no return) and raw telegram.
    using ScanSink = std::function<void(double t_s, std::span<const std::int32_t> ranges,
                                        std::span<const std::uint8_t> telegram)>;
    // From now on scans go to `scans_csv` (and to `also` and `observe`, if set), on a thread of
    // the session's own.
    void StartLogging(const std::filesystem::path& scans_csv, ScanSink also = {},
                      std::function<void(const LiveScan&)> observe = {});
    const std::string& Unit() const;
    // Set once logging stopped on an error (scans.csv could not be written, the unit went away):
    // what happened. The run then stops, for a rig must not move unrecorded.
    std::optional<std::string> LoggingFailure() const;
    // After the gantry run: takes every scan still in flight, stops, and says what happened.
    // `poses` must be closed first (the emulated unit stops measuring then).
    SensorSummary Finish();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace sistr::experiments
