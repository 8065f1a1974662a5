#pragma once
// The carriage's true pose over the run, as the emulated drives step (before encoder noise):
// written by the drive emulator's thread, read by the emulated sensor's, which must not take a
// scan before the pose at its time is known.
#include <condition_variable>
#include <mutex>
#include <optional>

#include "sistr/core/trajectory.hpp"

namespace sistr::experiments {

class TruePoseHistory {
  public:
    // Appends the pose at t (s, strictly increasing).
    void Record(double t, const Pose& pose);
    // No more poses will come (the run ended or failed).
    void Close();
    // The pose at t, interpolated; waits until a pose at or after t is known. nullopt when the
    // history closed before reaching t.
    std::optional<Pose> WaitForPoseAt(double t);

  private:
    std::mutex mutex_;
    std::condition_variable arrived_;
    Trajectory poses_;
    bool closed_ = false;
};

}  // namespace sistr::experiments
