#pragma once
// The native store: one SQLite file (WAL journal) holding runs, their conditions, gantry
// samples, scans (raw LMS200 telegram bytes and decoded ranges), events, and the recording.json,
// experiment file and scene that go with each run. Doubles are kept as IEEE binary64 and ranges
// as int32 little-endian blobs, so a recording read back is the one written, bit for bit.
//
// Schema version: `PRAGMA user_version` and the `meta` table's `schema_version`. A store written
// by a newer build is refused; a corrupt or truncated file is refused (PRAGMA quick_check); in
// both cases the file is not changed.
#include <cstdint>
#include <filesystem>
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
    std::filesystem::path file_;
    sqlite3* db_ = nullptr;
};

}  // namespace sistr::store
