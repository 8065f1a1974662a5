#include "interrupted_runs.hpp"

#include <chrono>
#include <ctime>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "sistr/core/error.hpp"
#include "sqlite_handle.hpp"
#include "writer_lock.hpp"

namespace sistr::store {
namespace {

std::string UtcNowText() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char text[32];
    std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

bool AnyRunRecording(sqlite3* db, const std::filesystem::path& file) {
    Statement any(db, file, "SELECT 1 FROM runs WHERE status = 'recording' LIMIT 1");
    return any.Step();
}

bool StillRecording(sqlite3* db, const std::filesystem::path& file, std::int64_t run) {
    Statement status(db, file, "SELECT 1 FROM runs WHERE id = ? AND status = 'recording'");
    status.Bind(1, run);
    return status.Step();
}

}  // namespace

std::vector<RunWithoutWriter> RunsWithoutWriter(sqlite3* db, const std::filesystem::path& file) {
    std::vector<RunWithoutWriter> orphans;
    if (!AnyRunRecording(db, file)) return orphans;
    const LivenessProbe locks(WriterLockFile(file));
    {
        Statement recording(db, file,
                            "SELECT id, name, metadata_json FROM runs WHERE status = 'recording'");
        while (recording.Step()) {
            if (!locks.Held(recording.Int(0)))
                orphans.push_back({recording.Int(0), recording.Text(1), recording.Text(2)});
        }
    }
    std::erase_if(orphans,
                  [&](const RunWithoutWriter& run) { return !StillRecording(db, file, run.id); });
    return orphans;
}

std::string InterruptedMessage() {
    return "the recorder ended without closing the run (killed, crashed or the power was cut): "
           "no process held its writer lock when the store was opened at " +
           UtcNowText() + "; the samples and scans committed before are kept";
}

std::string MarkedInterrupted(const std::string& metadata_json, const std::string& message) {
    nlohmann::ordered_json meta = nlohmann::ordered_json::parse(metadata_json, nullptr, false);
    if (!meta.is_object()) return metadata_json;
    if (!meta.contains("run") || !meta["run"].is_object())
        meta["run"] = nlohmann::ordered_json::object();
    meta["run"]["status"] = kInterruptedStatus;
    meta["run"]["message"] = message;
    return meta.dump(2) + "\n";
}

void MarkRunsWithoutWriter(sqlite3* db, const std::filesystem::path& file) {
    if (!AnyRunRecording(db, file)) return;
    Exec(db, file, "BEGIN IMMEDIATE");
    try {
        const std::vector<RunWithoutWriter> orphans = RunsWithoutWriter(db, file);
        const std::string message = InterruptedMessage();
        {
            Statement mark(db, file, "UPDATE runs SET status = ?, metadata_json = ? WHERE id = ?");
            for (const RunWithoutWriter& run : orphans) {
                mark.Bind(1, std::string_view(kInterruptedStatus));
                mark.Bind(2, std::string_view(MarkedInterrupted(run.metadata_json, message)));
                mark.Bind(3, run.id);
                mark.Step();
                mark.Reset();
            }
        }
        Exec(db, file, "COMMIT");
    } catch (const Error&) {
        sqlite3_exec(db, "ROLLBACK", nullptr, nullptr, nullptr);
        throw;
    }
}

}  // namespace sistr::store
