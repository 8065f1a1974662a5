#include "sistr/reports/run_conditions.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <system_error>

#include "html_report.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/recording/recorder_lock.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scene.hpp"

namespace sistr::reports {
namespace {

using Json = nlohmann::ordered_json;
using Rows = std::vector<std::pair<std::string, std::string>>;

std::string Count(std::size_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

std::string SceneSummary(const recording::Scene& s) {
    return Count(s.boxes.size(), "box", "boxes") + ", " +
           Count(s.cylinders.size(), "cylinder", "cylinders") + ", " +
           Count(s.wires.size(), "wire", "wires") + ", " +
           Count(s.foliage.size(), "foliage volume", "foliage volumes") +
           "; floor at z = " + Fixed(s.floor_z, 3) + " m";
}

std::string SceneRow(const recording::RecordingMetadata& meta, const std::filesystem::path& dir) {
    if (!meta.scene_inline_json.empty()) {
        return "inline: " + SceneSummary(recording::ParseScene(meta.scene_inline_json, "scene"));
    }
    if (meta.scene_path.empty()) return "none (a field recording)";
    const std::filesystem::path file = dir / meta.scene_path;
    std::error_code error;
    if (!std::filesystem::exists(file, error)) return meta.scene_path + " (not in the recording)";
    try {
        return meta.scene_path + ": " + SceneSummary(recording::ReadScene(file));
    } catch (const Error& e) {
        return meta.scene_path + " (unreadable: " + e.what() + ")";
    }
}

// Keys the project does not know, shown as they are: objects flattened, "run.sensor.scans".
void Flatten(const std::string& label, const Json& value, Rows& rows) {
    if (value.is_object() && !value.empty()) {
        for (const auto& [key, child] : value.items()) Flatten(label + "." + key, child, rows);
    } else if (value.is_string()) {
        rows.emplace_back(label, value.get<std::string>());
    } else {
        rows.emplace_back(label, value.dump());
    }
}

std::string ValueText(const Json& value) {
    return value.is_string() ? value.get<std::string>() : value.dump();
}

RunEvent ReadEvent(const Json& entry) {
    RunEvent event;
    if (!entry.is_object()) {
        event.text = entry.dump();
        return event;
    }
    std::string described;
    for (const auto& [key, value] : entry.items()) {
        if (key == "t" && value.is_number()) {
            event.t_s = Fixed(value.get<double>(), 3);
        } else if (key == "kind") {
            event.kind = ValueText(value);
        } else if (key == "text") {
            event.text = ValueText(value);
        } else {
            described += (described.empty() ? "" : ", ") + key + ": " + ValueText(value);
        }
    }
    if (event.text.empty())
        event.text = described;
    else if (!described.empty())
        event.text += " (" + described + ")";
    return event;
}

// The run object's rows, with its events (a list) taken apart into `events`. A "running" run
// whose recorder is gone was interrupted, which recording.json, never rewritten, cannot say.
void RunObject(const Json& run, const std::filesystem::path& dir, RunConditions& c) {
    for (const auto& [key, value] : run.items()) {
        if (key == "events" && value.is_array()) {
            for (const Json& entry : value) c.events.push_back(ReadEvent(entry));
        } else if (key == "status" && value == "running" && recording::RecorderGone(dir)) {
            c.rows.emplace_back("run.status",
                                "interrupted (recording.json says running, but no process holds "
                                "its recorder.lock: the recorder died)");
        } else {
            Flatten("run." + key, value, c.rows);
        }
    }
}

}  // namespace

RunConditions ReadRunConditions(const std::filesystem::path& dir) {
    const recording::RecordingMetadata meta = recording::ReadRecordingMetadata(dir);
    const recording::SensorInfo& s = meta.sensor;
    RunConditions c;
    c.name = meta.name;
    Rows& rows = c.rows;
    rows.emplace_back("name", meta.name);
    rows.emplace_back("recording", dir.string());
    rows.emplace_back("sensor", s.model + ", " + Fixed(s.fov_deg, 1) + " deg at " +
                                    Fixed(s.res_deg, 2) + " deg (" + std::to_string(s.BeamCount()) +
                                    " beams)");
    rows.emplace_back("sensor units", std::string(recording::RangeUnitName(s.units)) +
                                          ", max range " + Fixed(s.max_range_m, 2) + " m");
    const Pose& m = s.mount;
    rows.emplace_back("sensor mount",
                      "xyz (" + Fixed(m[Axis::kX], 3) + ", " + Fixed(m[Axis::kY], 3) + ", " +
                          Fixed(m[Axis::kZ], 3) + ") m, rpy (" + Fixed(m[Axis::kRoll], 4) + ", " +
                          Fixed(m[Axis::kPitch], 4) + ", " + Fixed(m[Axis::kYaw], 4) + ") rad");
    rows.emplace_back("scene", SceneRow(meta, dir));
    if (!meta.notes.empty()) rows.emplace_back("notes", meta.notes);
    const Json sensor_unknown = Json::parse(meta.sensor_unknown_json);
    for (const auto& [key, value] : sensor_unknown.items()) Flatten("sensor." + key, value, rows);
    const Json unknown = Json::parse(meta.unknown_json);
    for (const auto& [key, value] : unknown.items()) {
        if (key == "run" && value.is_object()) {
            RunObject(value, dir, c);
        } else {
            Flatten(key, value, rows);
        }
    }
    return c;
}

}  // namespace sistr::reports
