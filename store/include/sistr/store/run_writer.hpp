#pragma once
// Records one run into a RunStore as it happens. Appends go to an in-memory buffer that is
// committed in one transaction whenever `commit_interval` of wall time has passed since the last
// commit (checked on every append), when `max_buffered_rows` are waiting, and on Flush and Close.
// With WAL and synchronous=NORMAL a process killed by SIGKILL keeps every committed row (only an OS
// crash or power cut can lose the last commits), and the store opens cleanly afterwards.
//
// A writer holds its run's writer lock from its construction to Close (or its destruction): a
// run left "recording" whose lock is free, because the writer died or was destroyed unclosed, is
// marked "interrupted" the next time any process opens the store (writer_lock.hpp says how).
#include <chrono>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/store/run_store.hpp"

namespace sistr {
class LivenessLock;
}

namespace sistr::store {

struct WriterConfig {
    std::chrono::milliseconds commit_interval{100};
    // Also commit once this many rows are buffered, so a writer faster than the rig's rates
    // still commits in bounded time and memory.
    std::size_t max_buffered_rows = 16384;
};

class RunWriter {
  public:
    // Inserts the run (committed at once, status "recording") and takes its writer lock before
    // the run is visible to other connections. Throws sistr::Error when recording.json's text or
    // the scene is invalid, or the lock cannot be taken (the store is then unchanged).
    RunWriter(RunStore& store, const RunDocuments& documents, WriterConfig config = {});
    ~RunWriter();  // commits what is buffered; errors there are lost, call Close to see them
    RunWriter(const RunWriter&) = delete;
    RunWriter& operator=(const RunWriter&) = delete;

    std::int64_t RunId() const { return run_id_; }
    int Beams() const { return beams_; }  // from the sensor block: fov_deg / res_deg + 1

    // Each throws sistr::Error when its time does not increase (per stream) or, for scans,
    // when the row does not have Beams() ranges.
    void AppendGantry(const GantrySample& sample);
    void AppendScan(double t, std::span<const std::int32_t> ranges,
                    std::span<const std::uint8_t> raw_telegram);
    void AppendEvent(double t, const std::string& kind, const std::string& text);
    void SetCondition(const std::string& key, const std::string& value);
    // Marks the run as having a scans.csv even before its first scan (an import of a header-only
    // scans.csv).
    void DeclareScansFile();

    void Flush();                           // commits the buffer now
    void Close(const std::string& status);  // commits, sets the run's status, releases the lock
    // Commits and sets the run's status and its final recording.json (a run that recorded
    // writes its metadata again at the end: status, counters, events). Throws sistr::Error when
    // the text is not a valid recording.json.
    void Close(const std::string& status, const std::string& metadata_json);

    // Rows of each stream committed so far (what survives a SIGKILL now).
    std::size_t CommittedGantry() const { return committed_gantry_; }
    std::size_t CommittedScans() const { return committed_scans_; }

  private:
    void CommitIfDue();
    void Commit();

    struct BufferedScan {
        double t;
        std::vector<std::uint8_t> ranges_le;
        std::vector<std::uint8_t> telegram;
    };
    RunStore& store_;
    WriterConfig config_;
    std::unique_ptr<LivenessLock> lock_;
    std::int64_t run_id_ = 0;
    int beams_ = 0;
    bool closed_ = false;
    bool scans_file_ = false;
    std::chrono::steady_clock::time_point last_commit_;
    std::vector<GantrySample> gantry_;
    std::vector<BufferedScan> scans_;
    std::vector<StoredEvent> events_;
    std::vector<std::pair<std::string, std::string>> conditions_;
    std::size_t committed_gantry_ = 0;
    std::size_t committed_scans_ = 0;
    std::size_t appended_gantry_ = 0;
    std::size_t appended_scans_ = 0;
    double last_gantry_t_ = 0.0;
    double last_scan_t_ = 0.0;
};

}  // namespace sistr::store
