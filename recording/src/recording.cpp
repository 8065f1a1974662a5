#include "sistr/recording/recording.hpp"

#include "sistr/core/error.hpp"
#include "sistr/recording/gantry_csv.hpp"

namespace sistr::recording {

namespace fs = std::filesystem;

fs::path PathInsideRecording(const fs::path& dir, const std::string& relative, const char* field) {
    const fs::path path(relative);
    for (const auto& part : path) {
        if (part == "..") {
            throw Error((dir / "recording.json").string() + ": field '" + field + "': '" +
                        relative + "' leaves the recording directory");
        }
    }
    if (path.is_absolute()) {
        throw Error((dir / "recording.json").string() + ": field '" + field + "': '" + relative +
                    "' must be relative to the recording directory");
    }
    return dir / path;
}

Recording ReadRecording(const fs::path& dir, const ReadOptions& options) {
    if (!fs::is_directory(dir)) throw Error(dir.string() + ": not a recording directory");
    Recording r;
    r.dir = dir;
    r.metadata = ReadRecordingMetadata(dir);
    r.gantry = ReadGantryCsv(dir / "gantry.csv");
    r.has_scans = fs::exists(dir / "scans.csv");
    if (r.has_scans) {
        r.scans = ReadScansCsv(dir / "scans.csv", r.metadata.sensor.BeamCount());
    } else if (options.need_scans) {
        throw Error((dir / "scans.csv").string() + ": missing; this analysis needs the scans");
    }
    if (options.read_scene) {
        if (!r.metadata.scene_path.empty()) {
            r.scene = ReadScene(PathInsideRecording(dir, r.metadata.scene_path, "scene"));
        } else if (!r.metadata.scene_inline_json.empty()) {
            r.scene = ParseScene(r.metadata.scene_inline_json,
                                 (dir / "recording.json").string() + ": scene");
        }
    }
    return r;
}

}  // namespace sistr::recording
