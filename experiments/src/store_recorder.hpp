#pragma once
// A run's copy in the native store, written beside its recording directory: gantry samples from
// the control loop's thread, scans (ranges and the raw telegram) from the logger's, events and
// the final recording.json at the end. A store that fails (disk full, locked) records nothing
// more; the run loop sees Problem() and brings the rig to a controlled stop.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <span>
#include <string>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/experiments/planned_run.hpp"

namespace sistr::store {
class RunStore;
class RunWriter;
}  // namespace sistr::store

namespace sistr::experiments {

class StoreRecorder {
  public:
    // Opens (or creates) the store and inserts the run from the files already in `recording_dir`
    // (recording.json, experiment.yaml, scene.json). Throws sistr::Error when the store cannot be
    // opened: nothing has moved yet then.
    StoreRecorder(const std::filesystem::path& store_file,
                  const std::filesystem::path& recording_dir);
    ~StoreRecorder();

    std::int64_t RunId() const { return run_id_; }
    void AppendGantry(const GantrySample& sample);
    void AppendScan(double t, std::span<const std::int32_t> ranges,
                    std::span<const std::uint8_t> telegram);
    // Events, the final status and recording.json (read again from the directory).
    void Finish(const PlannedRun& plan, const std::string& status);
    // "" while all is well.
    std::string Problem() const;

  private:
    template <typename Write>
    void Guarded(Write&& write);

    std::filesystem::path recording_dir_;
    std::unique_ptr<store::RunStore> store_;
    std::unique_ptr<store::RunWriter> writer_;
    std::int64_t run_id_ = 0;
    mutable std::mutex mutex_;
    std::string problem_;
};

}  // namespace sistr::experiments
