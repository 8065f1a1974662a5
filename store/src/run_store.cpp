#include "sistr/store/run_store.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <system_error>
#include <utility>

#include "interrupted_runs.hpp"
#include "range_blob.hpp"
#include "schema.hpp"
#include "sistr/core/error.hpp"
#include "sqlite_handle.hpp"
#include "store_file.hpp"

namespace sistr::store {
namespace {

std::int64_t IntPragma(sqlite3* db, const std::filesystem::path& file, const std::string& name) {
    Statement pragma(db, file, "PRAGMA " + name);
    return pragma.Step() ? pragma.Int(0) : 0;
}

std::int64_t Count(sqlite3* db, const std::filesystem::path& file, const std::string& sql) {
    Statement count(db, file, sql);
    return count.Step() ? count.Int(0) : 0;
}

// quick_check reads every page: a truncated or overwritten file fails here, before any write.
void CheckIntegrity(sqlite3* db, const std::filesystem::path& file) {
    std::string problems;
    try {
        Statement check(db, file, "PRAGMA quick_check");
        while (check.Step()) {
            const std::string row = check.Text(0);
            if (row != "ok") problems += (problems.empty() ? "" : "; ") + row;
        }
    } catch (const Error&) {
        throw Error(file.string() +
                    ": not a readable sistr store (corrupt or truncated?): " + sqlite3_errmsg(db));
    }
    if (!problems.empty()) {
        throw Error(file.string() +
                    ": corrupt store (PRAGMA quick_check): " + problems.substr(0, 300));
    }
}

std::size_t CountRows(sqlite3* db, const std::filesystem::path& file, const char* table,
                      std::int64_t run) {
    Statement count(db, file, std::string("SELECT count(*) FROM ") + table + " WHERE run_id = ?");
    count.Bind(1, run);
    count.Step();
    return static_cast<std::size_t>(count.Int(0));
}

}  // namespace

RunStore::RunStore(const std::filesystem::path& file, OpenMode mode) : file_(file) {
    try {
        Open(mode);
        // Once Open's statements are finalized: a statement still open would hold a read
        // snapshot that cannot become the write transaction this takes.
        if (read_only_because_.empty()) {
            MarkRunsWithoutWriter(db_, file_);
        } else {
            ShowRunsWithoutWriter();
        }
    } catch (...) {
        Close();
        throw;
    }
}

// A store that cannot be written keeps saying "recording": what it returns says "interrupted"
// instead, as a writable one would have marked it, and the notes say the file was not changed.
void RunStore::ShowRunsWithoutWriter() {
    notes_.push_back(file_.string() + ": opened read-only (" + read_only_because_ +
                     "): nothing is written to it");
    std::vector<RunWithoutWriter> orphans;
    try {
        orphans = RunsWithoutWriter(db_, file_);
    } catch (const Error& error) {
        notes_.push_back(std::string("whether the recorders of its runs still \"recording\" live "
                                     "cannot be told, so they are shown as recording: ") +
                         error.what());
        return;
    }
    const std::string message = InterruptedMessage() + "; the store is read-only (" +
                                read_only_because_ +
                                "), so it was not marked there and still says \"recording\"";
    for (const RunWithoutWriter& run : orphans) {
        shown_interrupted_.emplace(run.id, message);
        notes_.push_back("run " + std::to_string(run.id) + " (" + run.name +
                         ") lost its recorder (no process holds its writer lock): shown "
                         "interrupted, but the read-only file still says recording");
    }
}

RunStore::~RunStore() { Close(); }

void RunStore::Close() {
    sqlite3_close(db_);
    db_ = nullptr;
    if (copy_dir_.empty()) return;
    std::error_code ignored;  // a temporary copy left behind harms nothing
    std::filesystem::remove_all(copy_dir_, ignored);
}

void RunStore::Open(OpenMode mode) {
    const bool exists = std::filesystem::exists(file_);
    if (!exists && mode == OpenMode::kExistingOnly) {
        throw Error(file_.string() +
                    ": no store here (sistr import creates one; --store or "
                    "SISTR_STORE name another)");
    }
    OpenedStoreFile opened = OpenStoreFile(file_, !exists);
    db_ = opened.db;
    read_only_because_ = std::move(opened.read_only_because);
    copy_dir_ = std::move(opened.copy_dir);
    sqlite3_busy_timeout(db_, 5000);
    CheckIntegrity(db_, file_);
    const std::int64_t version = IntPragma(db_, file_, "user_version");
    if (version > kSchemaVersion) {
        throw Error(file_.string() + ": store schema version " + std::to_string(version) +
                    " is newer than this build's version " + std::to_string(kSchemaVersion) +
                    "; open it with a newer sistr");
    }
    if (version == 0) {
        if (Count(db_, file_, "SELECT count(*) FROM sqlite_master") > 0) {
            throw Error(file_.string() +
                        ": an SQLite database but not a sistr store "
                        "(user_version 0 and tables present)");
        }
        if (!read_only_because_.empty()) {
            throw Error(file_.string() + ": an empty file, not a sistr store, and read-only (" +
                        read_only_because_ + "), so none can be made in it");
        }
        // A scan row (361 x 4 range bytes + a 732-byte telegram) is over half a 4 KiB page;
        // 16 KiB pages hold seven. The page size is fixed when the first table is created.
        Exec(db_, file_, "PRAGMA page_size = 16384");
        Exec(db_, file_, "PRAGMA journal_mode = WAL");
        Exec(db_, file_, std::string("BEGIN;") + kCreateSchema + "COMMIT;");
    }
    if (!read_only_because_.empty()) return;  // read as it is: nothing to set for writing
    Statement journal(db_, file_, "PRAGMA journal_mode = WAL");
    if (!journal.Step() || journal.Text(0) != "wal") {
        throw Error(file_.string() + ": cannot switch the store to WAL journaling");
    }
    Exec(db_, file_, "PRAGMA synchronous = NORMAL; PRAGMA foreign_keys = ON");
}

void RunStore::RequireWritable(const std::string& what) const {
    if (read_only_because_.empty()) return;
    throw Error(file_.string() + ": cannot " + what + ": the store is read-only (" +
                read_only_because_ + ")");
}

std::vector<RunSummary> RunStore::ListRuns() const {
    std::vector<RunSummary> runs;
    Statement ids(db_, file_, "SELECT id FROM runs ORDER BY id");
    while (ids.Step()) runs.push_back(Summary(ids.Int(0)));
    return runs;
}

std::optional<std::int64_t> RunStore::FindRun(const std::string& id_or_name) const {
    const bool digits = !id_or_name.empty() && id_or_name.size() < 18 &&
                        std::all_of(id_or_name.begin(), id_or_name.end(),
                                    [](char c) { return c >= '0' && c <= '9'; });
    if (digits) {
        Statement by_id(db_, file_, "SELECT id FROM runs WHERE id = ?");
        by_id.Bind(1, static_cast<std::int64_t>(std::stoll(id_or_name)));
        if (by_id.Step()) return by_id.Int(0);
    }
    Statement by_name(db_, file_, "SELECT id FROM runs WHERE name = ? ORDER BY id DESC LIMIT 1");
    by_name.Bind(1, std::string_view(id_or_name));
    if (by_name.Step()) return by_name.Int(0);
    return std::nullopt;
}

RunSummary RunStore::Summary(std::int64_t run) const {
    Statement row(db_, file_, "SELECT name, status, started_utc FROM runs WHERE id = ?");
    row.Bind(1, run);
    if (!row.Step()) throw Error(file_.string() + ": no run " + std::to_string(run));
    RunSummary summary;
    summary.id = run;
    summary.name = row.Text(0);
    const auto shown = shown_interrupted_.find(run);
    summary.status = shown == shown_interrupted_.end() ? row.Text(1) : kInterruptedStatus;
    summary.started_utc = row.Text(2);
    summary.gantry_samples = CountRows(db_, file_, "gantry", run);
    summary.scans = CountRows(db_, file_, "scans", run);
    summary.events = CountRows(db_, file_, "events", run);
    return summary;
}

RunDocuments RunStore::Documents(std::int64_t run) const {
    Statement row(db_, file_,
                  "SELECT metadata_json, experiment_text, scene_json FROM runs WHERE id = ?");
    row.Bind(1, run);
    if (!row.Step()) throw Error(file_.string() + ": no run " + std::to_string(run));
    const auto shown = shown_interrupted_.find(run);
    std::string metadata_json = row.Text(0);
    if (shown != shown_interrupted_.end())
        metadata_json = MarkedInterrupted(metadata_json, shown->second);
    return {std::move(metadata_json), row.Text(1), row.Text(2)};
}

bool RunStore::HasScansFile(std::int64_t run) const {
    Statement row(db_, file_, "SELECT scans_file FROM runs WHERE id = ?");
    row.Bind(1, run);
    return row.Step() && row.Int(0) != 0;
}

std::vector<std::pair<std::string, std::string>> RunStore::Conditions(std::int64_t run) const {
    Statement rows(db_, file_, "SELECT key, value FROM conditions WHERE run_id = ? ORDER BY key");
    rows.Bind(1, run);
    std::vector<std::pair<std::string, std::string>> out;
    while (rows.Step()) out.emplace_back(rows.Text(0), rows.Text(1));
    return out;
}

std::vector<GantrySample> RunStore::Gantry(std::int64_t run) const {
    Statement rows(
        db_, file_,
        "SELECT t, cmd_x, cmd_y, cmd_z, cmd_roll, cmd_pitch, cmd_yaw, enc_x, enc_y, "
        "enc_z, enc_roll, enc_pitch, enc_yaw FROM gantry WHERE run_id = ? ORDER BY rowid");
    rows.Bind(1, run);
    std::vector<GantrySample> samples;
    while (rows.Step()) {
        GantrySample s;
        s.t = rows.Double(0);
        for (int i = 0; i < kAxisCount; ++i) {
            s.commanded.values[i] = rows.Double(1 + i);
            s.encoder.values[i] = rows.Double(1 + kAxisCount + i);
        }
        samples.push_back(s);
    }
    return samples;
}

StoredScans RunStore::Scans(std::int64_t run) const {
    Statement beams(db_, file_, "SELECT beams FROM runs WHERE id = ?");
    beams.Bind(1, run);
    if (!beams.Step()) throw Error(file_.string() + ": no run " + std::to_string(run));
    StoredScans out;
    out.table.beams = static_cast<int>(beams.Int(0));
    Statement rows(db_, file_,
                   "SELECT t, ranges, telegram FROM scans WHERE run_id = ? ORDER BY rowid");
    rows.Bind(1, run);
    while (rows.Step()) {
        out.table.t.push_back(rows.Double(0));
        const auto ranges = rows.Blob(1);
        if (ranges.size() != static_cast<std::size_t>(out.table.beams) * 4) {
            throw Error(file_.string() + ": run " + std::to_string(run) + " scan at t=" +
                        std::to_string(rows.Double(0)) + " has " + std::to_string(ranges.size()) +
                        " range bytes, expected " + std::to_string(out.table.beams * 4));
        }
        DecodeRanges(ranges, out.table.ranges);
        const auto telegram = rows.Blob(2);
        out.telegrams.emplace_back(telegram.begin(), telegram.end());
    }
    return out;
}

std::vector<StoredEvent> RunStore::Events(std::int64_t run) const {
    Statement rows(db_, file_, "SELECT t, kind, text FROM events WHERE run_id = ? ORDER BY rowid");
    rows.Bind(1, run);
    std::vector<StoredEvent> events;
    while (rows.Step()) events.push_back({rows.Double(0), rows.Text(1), rows.Text(2)});
    return events;
}

void RunStore::BeginTransaction() {
    RequireWritable("write to it");
    Exec(db_, file_, "BEGIN IMMEDIATE");
}
void RunStore::CommitTransaction() { Exec(db_, file_, "COMMIT"); }
void RunStore::RollbackTransaction() { Exec(db_, file_, "ROLLBACK"); }

}  // namespace sistr::store
