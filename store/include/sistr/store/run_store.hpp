#pragma once
// The native store: one SQLite file (WAL journal) holding runs, their conditions, gantry
// samples, scans (raw LMS200 telegram bytes and decoded ranges), events, and the recording.json,
// experiment file and scene that go with each run. Doubles are kept as IEEE binary64 and ranges
// as int32 little-endian blobs, so a recording read back is the one written, bit for bit.
//
// Schema version: `PRAGMA user_version` and the `meta` table's `schema_version`. A store written
// by a newer build is refused; a corrupt or truncated file is refused (PRAGMA quick_check); in
// both cases the file is not changed. A store this process may not write (the file or its
// directory not writable, a read-only mount) is opened for reading only (store_file.hpp): it is
// listed, exported and reported, and any write is refused naming the file and why.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/recording/scans_csv.hpp"

struct sqlite3;

namespace sistr::store {

inline constexpr int kSchemaVersion = 1;

struct RunSummary {
    std::int64_t id = 0;
    std::string name;
    std::string status;       // "recording", "imported", or what RunWriter::Close was given
    std::string started_utc;  // ISO 8601, as recording.json's run.started_utc when it has one
    std::size_t gantry_samples = 0;
    std::size_t scans = 0;
    std::size_t events = 0;
};

// What a run was started with: the texts are stored verbatim.
struct RunDocuments {
    std::string metadata_json;    // recording.json's text
    std::string experiment_text;  // the experiment file that produced the run ("" if none)
    std::string scene_json;       // the scene file's text ("" if none)
};

struct StoredEvent {
    double t = 0.0;    // s on the run's clock
    std::string kind;  // "clip", "fault", "smoke_on", "smoke_off", ...
    std::string text;
};

struct StoredScans {
    recording::ScanTable table;                        // times and decoded ranges
    std::vector<std::vector<std::uint8_t>> telegrams;  // raw bytes per scan (empty if imported)
};

enum class OpenMode { kCreateIfMissing, kExistingOnly };

// One run of another store as `MergeFrom` found it.
struct MergedRun {
    std::int64_t source_id = 0;
    std::int64_t id = 0;  // its id here (the existing one when it was already here)
    std::string name;
    bool already_present = false;  // same name, start time and recording.json: not copied again
};

class RunWriter;

class RunStore {
  public:
    // Opens the store at `file`, creating it (and its schema) when missing and allowed.
    // Throws sistr::Error naming the file: missing (kExistingOnly), not a database, corrupt,
    // or from a newer schema (both versions named).
    explicit RunStore(const std::filesystem::path& file,
                      OpenMode mode = OpenMode::kCreateIfMissing);
    ~RunStore();
    RunStore(const RunStore&) = delete;
    RunStore& operator=(const RunStore&) = delete;

    const std::filesystem::path& File() const { return file_; }
    // Empty when the store was opened for writing; else why it could only be read. A run still
    // "recording" whose recorder is gone (interrupted_runs.hpp) is then returned as
    // "interrupted", its recording.json's run.status and run.message too, as a writable store
    // marks it, but the file is not changed.
    const std::string& ReadOnlyBecause() const { return read_only_because_; }
    // What a person should know of how the store was opened (read-only, runs shown interrupted
    // but not marked, recorders whose liveness cannot be told), one sentence each; for stderr.
    const std::vector<std::string>& Notes() const { return notes_; }

    std::vector<RunSummary> ListRuns() const;
    // A run by its id ("12") or its name; the newest of several with that name.
    std::optional<std::int64_t> FindRun(const std::string& id_or_name) const;
    RunSummary Summary(std::int64_t run) const;  // throws sistr::Error for an unknown id
    RunDocuments Documents(std::int64_t run) const;
    bool HasScansFile(std::int64_t run) const;  // the run has a scans.csv, possibly empty
    std::vector<std::pair<std::string, std::string>> Conditions(std::int64_t run) const;
    std::vector<GantrySample> Gantry(std::int64_t run) const;
    StoredScans Scans(std::int64_t run) const;
    std::vector<StoredEvent> Events(std::int64_t run) const;

    // Everything between Begin and Commit is one transaction (RunWriter commits nest inside it):
    // an import that fails leaves the store as it was.
    void BeginTransaction();
    void CommitTransaction();
    void RollbackTransaction();

    // Copies every run of the store `other` (a shard's store) into this one, in one transaction:
    // runs, conditions, gantry samples, scans with their telegrams, events, bit for bit, with new
    // ids. A run already here (same name, start time and recording.json) is not copied twice, so
    // merging a shard again changes nothing. `other` is checked first (readable, not corrupt, not
    // of a newer schema); on any failure this store is left as it was.
    std::vector<MergedRun> MergeFrom(const std::filesystem::path& other);

  private:
    friend class RunWriter;
    void Open(OpenMode mode);
    void Close();  // the connection, and the temporary copy read if any (store_file.hpp)
    void ShowRunsWithoutWriter();
    // Throws sistr::Error "FILE: cannot WHAT: the store is read-only (why)" when it is.
    void RequireWritable(const std::string& what) const;
    std::filesystem::path file_;
    sqlite3* db_ = nullptr;
    std::string read_only_because_;
    std::filesystem::path copy_dir_;
    std::map<std::int64_t, std::string> shown_interrupted_;  // run id -> run.message shown
    std::vector<std::string> notes_;
};

}  // namespace sistr::store
