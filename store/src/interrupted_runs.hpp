#pragma once
// A run whose recorder died (SIGKILL, a crash, a power cut) would say "recording" for ever: on
// opening, the store marks every run still "recording" whose writer lock nobody holds
// (writer_lock.hpp) as "interrupted", and says so in its recording.json's `run` object (status
// and message), so that `sistr runs`, an export and the reports of it all tell the same story.
// A store opened read-only cannot be marked: it shows such runs so, and writes nothing.
#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace sistr::store {

inline constexpr const char* kInterruptedStatus = "interrupted";

struct RunWithoutWriter {
    std::int64_t id = 0;
    std::string name;
    std::string metadata_json;
};

// Every run still "recording" whose writer lock nobody holds, each seen "recording" again after
// its lock was found free (a writer closes its run before it drops its lock, so a run closed in
// between is not taken for one whose writer died). Reads only. Throws sistr::Error naming the
// lock file when it exists but cannot be read.
std::vector<RunWithoutWriter> RunsWithoutWriter(sqlite3* db, const std::filesystem::path& file);

// Why such a run is interrupted, with the time it was found (UTC).
std::string InterruptedMessage();

// recording.json with run.status "interrupted" and run.message `message`; every other key kept in
// its place. A text that is no JSON object (it was validated when stored) is left as it is.
std::string MarkedInterrupted(const std::string& metadata_json, const std::string& message);

// In one write transaction, taken only when some run is "recording": a writer inserting its run
// holds the store's write lock until it holds its own lock too, so none is caught in between.
void MarkRunsWithoutWriter(sqlite3* db, const std::filesystem::path& store_file);

}  // namespace sistr::store
