#pragma once
// Between the store and the interchange directory (docs/recording-format.md)
// (recording.json, gantry.csv, scans.csv, the scene file, and the experiment file when the
// project wrote one). Export goes through recording/'s writers, so a directory the project
// wrote comes back byte for byte; recording.json keeps the keys this build does not know.
// Events and conditions have no place in the interchange format and stay in the store.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sistr/store/run_store.hpp"

namespace sistr::store {

// A recording directory read and validated completely, ready to store.
struct LoadedRecording {
    RunDocuments documents;
    std::vector<GantrySample> gantry;
    bool has_scans_file = false;
    recording::ScanTable scans;
    std::string status;  // recording.json's run.status, else "imported"
};

// Reads and validates DIR with recording/'s readers; errors name file, line and column.
LoadedRecording LoadRecording(const std::filesystem::path& dir);
// Stores it as one new run in a single transaction (rolled back on failure); returns its id.
std::int64_t StoreRecording(RunStore& store, const LoadedRecording& recording);

// LoadRecording then StoreRecording: reads and validates the whole directory with recording/'s
// readers first (errors name file, line and column), then stores it as one new run in a single
// transaction: when anything fails the store is left as it was. Returns the new run's id.
std::int64_t ImportRecording(RunStore& store, const std::filesystem::path& dir);

// Writes run `run` as an interchange directory `dir` (created if missing; files overwritten).
void ExportRun(const RunStore& store, std::int64_t run, const std::filesystem::path& dir);

}  // namespace sistr::store
