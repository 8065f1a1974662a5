#pragma once
// A whole recording directory (spec section 3) read and validated at once, for the analyses
// (diagnose, map, lz, report) that need metadata, gantry, scans and scene together.
#include <filesystem>
#include <optional>
#include <vector>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "sistr/recording/scene.hpp"

namespace sistr::recording {

struct Recording {
    std::filesystem::path dir;
    RecordingMetadata metadata;
    std::vector<GantrySample> gantry;
    bool has_scans = false;  // scans.csv may be absent for a gantry-only run
    ScanTable scans;
    std::optional<Scene> scene;  // absent for a field recording
};

struct ReadOptions {
    bool read_scene = true;   // mapping and landing zones must never look at the scene
    bool need_scans = false;  // a missing scans.csv is then an error naming the file
};

// Throws sistr::Error naming file, line and column for anything that violates the spec; a scene
// path that leaves the directory is refused.
Recording ReadRecording(const std::filesystem::path& dir, const ReadOptions& options = {});

// DIR/relative, refusing absolute paths and ".." (recording.json's `field` is named).
std::filesystem::path PathInsideRecording(const std::filesystem::path& dir,
                                          const std::string& relative, const char* field);

}  // namespace sistr::recording
