#include "sistr/store/run_writer.hpp"

#include <sqlite3.h>

#include <ctime>
#include <nlohmann/json.hpp>

#include "range_blob.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/csv_fields.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scene.hpp"
#include "sqlite_handle.hpp"
#include "writer_lock.hpp"

namespace sistr::store {
namespace {

std::string UtcNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char text[32];
    std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

// recording.json's run.started_utc when the project wrote it, otherwise now.
std::string StartedUtc(const recording::RecordingMetadata& meta) {
    const auto unknown = nlohmann::json::parse(meta.unknown_json);
    const auto run = unknown.find("run");
    if (run != unknown.end() && run->is_object()) {
        const auto started = run->find("started_utc");
        if (started != run->end() && started->is_string()) return started->get<std::string>();
    }
    return UtcNow();
}

}  // namespace

RunWriter::RunWriter(RunStore& store, const RunDocuments& documents, WriterConfig config)
    : store_(store), config_(config) {
    store_.RequireWritable("record a run into it (--store another, or --no-store)");
    const std::filesystem::path origin =
        "recording.json (new run in " + store.File().string() + ")";
    const recording::RecordingMetadata meta =
        recording::ParseRecordingMetadata(documents.metadata_json, origin);
    if (!documents.scene_json.empty()) {
        recording::ParseScene(documents.scene_json,
                              "scene (new run in " + store.File().string() + ")");
    }
    beams_ = meta.sensor.BeamCount();
    Statement insert(store_.db_, store_.file_,
                     "INSERT INTO runs(name, status, started_utc, beams, metadata_json, "
                     "experiment_text, scene_json) VALUES (?, 'recording', ?, ?, ?, ?, ?)");
    insert.Bind(1, std::string_view(meta.name));
    insert.Bind(2, std::string_view(StartedUtc(meta)));
    insert.Bind(3, static_cast<std::int64_t>(beams_));
    insert.Bind(4, std::string_view(documents.metadata_json));
    insert.Bind(5, std::string_view(documents.experiment_text));
    insert.Bind(6, std::string_view(documents.scene_json));
    // The run becomes visible with its lock held: a store opened in between never sees it
    // "recording" without a writer.
    Exec(store_.db_, store_.file_, "SAVEPOINT new_run");
    try {
        insert.Step();
        run_id_ = sqlite3_last_insert_rowid(store_.db_);
        lock_ = std::make_unique<LivenessLock>(WriterLockFile(store_.file_), run_id_);
        Exec(store_.db_, store_.file_, "RELEASE new_run");
    } catch (const Error&) {
        lock_.reset();
        sqlite3_exec(store_.db_, "ROLLBACK TO new_run; RELEASE new_run", nullptr, nullptr, nullptr);
        throw;
    }
    last_commit_ = std::chrono::steady_clock::now();
}

RunWriter::~RunWriter() {
    if (closed_) return;
    try {
        Commit();
    } catch (const Error&) {
        // Destructors must not throw; Close() is where a caller learns of a failed commit.
    }
}

void RunWriter::AppendGantry(const GantrySample& sample) {
    if (appended_gantry_ > 0 && !(sample.t > last_gantry_t_)) {
        throw Error(store_.file_.string() + ": run " + std::to_string(run_id_) +
                    ": gantry sample time " + recording::FormatNumber(sample.t) +
                    " does not increase after " + recording::FormatNumber(last_gantry_t_));
    }
    gantry_.push_back(sample);
    last_gantry_t_ = sample.t;
    ++appended_gantry_;
    CommitIfDue();
}

void RunWriter::AppendScan(double t, std::span<const std::int32_t> ranges,
                           std::span<const std::uint8_t> raw_telegram) {
    if (static_cast<int>(ranges.size()) != beams_) {
        throw Error(store_.file_.string() + ": run " + std::to_string(run_id_) + ": a scan of " +
                    std::to_string(ranges.size()) + " ranges, expected " + std::to_string(beams_));
    }
    if (appended_scans_ > 0 && !(t > last_scan_t_)) {
        throw Error(store_.file_.string() + ": run " + std::to_string(run_id_) + ": scan time " +
                    recording::FormatNumber(t) + " does not increase after " +
                    recording::FormatNumber(last_scan_t_));
    }
    scans_.push_back({t, EncodeRanges(ranges), {raw_telegram.begin(), raw_telegram.end()}});
    scans_file_ = true;
    last_scan_t_ = t;
    ++appended_scans_;
    CommitIfDue();
}

void RunWriter::AppendEvent(double t, const std::string& kind, const std::string& text) {
    events_.push_back({t, kind, text});
    CommitIfDue();
}

void RunWriter::SetCondition(const std::string& key, const std::string& value) {
    conditions_.emplace_back(key, value);
}

void RunWriter::DeclareScansFile() { scans_file_ = true; }

void RunWriter::CommitIfDue() {
    const std::size_t buffered = gantry_.size() + scans_.size() + events_.size();
    if (buffered >= config_.max_buffered_rows ||
        std::chrono::steady_clock::now() - last_commit_ >= config_.commit_interval) {
        Commit();
    }
}

void RunWriter::Flush() { Commit(); }

void RunWriter::Close(const std::string& status) {
    Commit();
    Statement update(store_.db_, store_.file_, "UPDATE runs SET status = ? WHERE id = ?");
    update.Bind(1, std::string_view(status));
    update.Bind(2, run_id_);
    update.Step();
    closed_ = true;
    lock_.reset();  // after the status is committed: no one sees the run unlocked and "recording"
}

void RunWriter::Close(const std::string& status, const std::string& metadata_json) {
    recording::ParseRecordingMetadata(
        metadata_json, store_.file_.string() + " (run " + std::to_string(run_id_) + ")");
    Commit();
    Statement update(store_.db_, store_.file_,
                     "UPDATE runs SET status = ?, metadata_json = ? WHERE id = ?");
    update.Bind(1, std::string_view(status));
    update.Bind(2, std::string_view(metadata_json));
    update.Bind(3, run_id_);
    update.Step();
    closed_ = true;
    lock_.reset();  // after the status is committed: no one sees the run unlocked and "recording"
}

// One savepoint per batch: a transaction of its own, or nested in the caller's (an import).
void RunWriter::Commit() {
    sqlite3* db = store_.db_;
    const std::filesystem::path& file = store_.file_;
    Exec(db, file, "SAVEPOINT batch");
    try {
        Statement gantry(db, file, "INSERT INTO gantry VALUES (?,?,?,?,?,?,?,?,?,?,?,?,?,?)");
        for (const GantrySample& s : gantry_) {
            gantry.Bind(1, run_id_);
            gantry.Bind(2, s.t);
            for (int i = 0; i < kAxisCount; ++i) {
                gantry.Bind(3 + i, s.commanded.values[i]);
                gantry.Bind(3 + kAxisCount + i, s.encoder.values[i]);
            }
            gantry.Step();
            gantry.Reset();
        }
        Statement scan(db, file, "INSERT INTO scans VALUES (?, ?, ?, ?)");
        for (const BufferedScan& s : scans_) {
            scan.Bind(1, run_id_);
            scan.Bind(2, s.t);
            scan.BindBlob(3, s.ranges_le);
            scan.BindBlob(4, s.telegram);
            scan.Step();
            scan.Reset();
        }
        Statement event(db, file, "INSERT INTO events VALUES (?, ?, ?, ?)");
        for (const StoredEvent& e : events_) {
            event.Bind(1, run_id_);
            event.Bind(2, e.t);
            event.Bind(3, std::string_view(e.kind));
            event.Bind(4, std::string_view(e.text));
            event.Step();
            event.Reset();
        }
        Statement condition(db, file, "INSERT OR REPLACE INTO conditions VALUES (?, ?, ?)");
        for (const auto& [key, value] : conditions_) {
            condition.Bind(1, run_id_);
            condition.Bind(2, std::string_view(key));
            condition.Bind(3, std::string_view(value));
            condition.Step();
            condition.Reset();
        }
        if (scans_file_) {
            Statement flag(db, file, "UPDATE runs SET scans_file = 1 WHERE id = ?");
            flag.Bind(1, run_id_);
            flag.Step();
        }
        Exec(db, file, "RELEASE batch");
    } catch (const Error&) {
        sqlite3_exec(db, "ROLLBACK TO batch; RELEASE batch", nullptr, nullptr, nullptr);
        throw;
    }
    committed_gantry_ += gantry_.size();
    committed_scans_ += scans_.size();
    gantry_.clear();
    scans_.clear();
    events_.clear();
    conditions_.clear();
    last_commit_ = std::chrono::steady_clock::now();
}

}  // namespace sistr::store
