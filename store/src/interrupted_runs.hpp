#pragma once
// A run whose recorder died (SIGKILL, a crash, a power cut) would say "recording" for ever: on
// opening, the store marks every run still "recording" whose writer lock nobody holds
// (writer_lock.hpp) as "interrupted", and says so in its recording.json's `run` object (status
// and message), so that `sistr runs`, an export and the reports of it all tell the same story.
#include <sqlite3.h>

#include <filesystem>

namespace sistr::store {

inline constexpr const char* kInterruptedStatus = "interrupted";

// In one write transaction, taken only when some run is "recording": a writer inserting its run
// holds the store's write lock until it holds its own lock too, so none is caught in between.
void MarkRunsWithoutWriter(sqlite3* db, const std::filesystem::path& store_file);

}  // namespace sistr::store
