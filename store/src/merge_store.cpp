// RunStore::MergeFrom: joins a shard's store into this one with SQLite's ATTACH, so samples are
// copied as stored (binary64 and blobs untouched) without passing through C++ types.
#include <sqlite3.h>

#include "sistr/core/error.hpp"
#include "sistr/store/run_store.hpp"
#include "sqlite_handle.hpp"

namespace sistr::store {
namespace {

constexpr const char* kRunColumns =
    "name, status, started_utc, beams, scans_file, metadata_json, experiment_text, scene_json";

// The per-run tables and the columns after run_id, in their stored order (rowid keeps it).
struct ChildTable {
    const char* name;
    const char* columns;
};
constexpr ChildTable kChildTables[] = {
    {"conditions", "key, value"},
    {"gantry",
     "t, cmd_x, cmd_y, cmd_z, cmd_roll, cmd_pitch, cmd_yaw, enc_x, enc_y, enc_z, enc_roll, "
     "enc_pitch, enc_yaw"},
    {"scans", "t, ranges, telegram"},
    {"events", "t, kind, text"},
};

std::optional<std::int64_t> ExistingCopy(sqlite3* db, const std::filesystem::path& file,
                                         std::int64_t source_id) {
    Statement find(
        db, file,
        "SELECT r.id FROM main.runs r JOIN src.runs s ON s.id = ? AND r.name = s.name AND "
        "r.started_utc = s.started_utc AND r.metadata_json = s.metadata_json LIMIT 1");
    find.Bind(1, source_id);
    if (find.Step()) return find.Int(0);
    return std::nullopt;
}

}  // namespace

std::vector<MergedRun> RunStore::MergeFrom(const std::filesystem::path& other) {
    RequireWritable("merge " + other.string() + " into it");
    if (std::filesystem::equivalent(std::filesystem::absolute(other),
                                    std::filesystem::absolute(file_))) {
        throw Error(other.string() + ": is the store being merged into");
    }
    { const RunStore check(other, OpenMode::kExistingOnly); }  // readable, intact, not newer

    Statement attach(db_, file_, "ATTACH DATABASE ? AS src");
    attach.Bind(1, other.string());
    attach.Step();
    std::vector<MergedRun> merged;
    try {
        BeginTransaction();
        try {
            Statement runs(db_, file_, "SELECT id, name FROM src.runs ORDER BY id");
            while (runs.Step()) {
                MergedRun run{runs.Int(0), 0, runs.Text(1), false};
                if (const auto existing = ExistingCopy(db_, file_, run.source_id)) {
                    run.id = *existing;
                    run.already_present = true;
                    merged.push_back(run);
                    continue;
                }
                Statement copy(db_, file_,
                               std::string("INSERT INTO main.runs(") + kRunColumns + ") SELECT " +
                                   kRunColumns + " FROM src.runs WHERE id = ?");
                copy.Bind(1, run.source_id);
                copy.Step();
                run.id = sqlite3_last_insert_rowid(db_);
                for (const ChildTable& table : kChildTables) {
                    Statement rows(db_, file_,
                                   std::string("INSERT INTO main.") + table.name + "(run_id, " +
                                       table.columns + ") SELECT ?, " + table.columns +
                                       " FROM src." + table.name +
                                       " WHERE run_id = ? ORDER BY rowid");
                    rows.Bind(1, run.id);
                    rows.Bind(2, run.source_id);
                    rows.Step();
                }
                merged.push_back(run);
            }
            CommitTransaction();
        } catch (...) {
            RollbackTransaction();
            throw;
        }
    } catch (...) {
        Exec(db_, file_, "DETACH DATABASE src");
        throw;
    }
    Exec(db_, file_, "DETACH DATABASE src");
    return merged;
}

}  // namespace sistr::store
