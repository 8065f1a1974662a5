#include "recording_directory.hpp"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sistr/aircraft_model/geodetic_frame.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/csv_writer.hpp"
#include "sistr/recording/scene.hpp"
#include "sistr/sensor/lms_measuring_mode.hpp"

namespace sistr::experiments {
namespace {

using Json = nlohmann::ordered_json;

// run.sensor.output: the measured-value mode of every row of scans.csv (the project's own key,
// docs/recording-format.md): "mode", and "samples" for a mean, "first"/"last" (values counted
// from 1) for a sub-range, whose other beams the rows hold as 0.
Json OutputJson(const sensor::LmsOutput& output) {
    Json j{{"mode", sensor::OutputModeName(output.mode)}};
    if (output.Mean()) j["samples"] = output.samples;
    if (output.SubRange()) {
        j["first"] = output.first;
        j["last"] = output.last;
    }
    return j;
}

// Rows reach the disk at least this often, so a run that dies keeps what it recorded.
constexpr std::size_t kFlushEverySamples = 10;

std::string UtcNow() {
    const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
    char text[32];
    std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
    return text;
}

// An empty scene (spec section 4): the floor alone.
constexpr const char* kEmptyScene = R"({
  "format": "sistr-scene/1",
  "floor_z": 0.0,
  "boxes": [],
  "cylinders": [],
  "wires": [],
  "foliage": []
}
)";

}  // namespace

RecordingDirectory::RecordingDirectory(const std::filesystem::path& dir, const Experiment& e,
                                       const std::string& rig_description)
    : dir_(dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw Error(dir.string() + ": cannot create the recording directory: " + ec.message());
    lock_ = std::make_unique<recording::RecorderLock>(dir);
    metadata_.name = e.name;
    metadata_.sensor = e.sensor;
    metadata_.scene_path = "scene.json";
    metadata_.notes = e.notes;
    Json run;
    run["experiment"] = "experiment.yaml";
    run["kind"] = ExperimentKindName(e.kind);
    run["seed"] = e.seed;
    run["rig"] = rig_description;
    run["clock"] = e.rig.controller.clock == rig::ClockMode::kWall ? "wall" : "accelerated";
    run["rate_hz"] = e.rig.controller.rate_hz;
    run["started_utc"] = UtcNow();
    run_json_ = run.dump();
    Json unknown;
    run["status"] = "running";
    unknown["run"] = run;
    metadata_.unknown_json = unknown.dump();
    recording::WriteRecordingMetadata(dir, metadata_);

    if (e.scene_file) {
        recording::WriteScene(dir / "scene.json", e.scene);
    } else {
        std::ofstream scene(dir / "scene.json");
        scene << kEmptyScene;
        if (!scene.flush()) throw Error((dir / "scene.json").string() + ": cannot write");
    }
    std::filesystem::copy_file(e.file, dir / "experiment.yaml",
                               std::filesystem::copy_options::overwrite_existing);
    gantry_ = std::make_unique<recording::GantryCsvWriter>(dir / "gantry.csv");
    gantry_->Flush();
}

void RecordingDirectory::WriteAircraftTrack(const Trajectory& track, const Experiment& e) {
    std::optional<aircraft::GeodeticFrame> frame;
    if (e.geodetic_origin) frame.emplace(*e.geodetic_origin);
    recording::CsvWriter csv(
        dir_ / "aircraft.csv",
        frame ? "t,x,y,z,roll,pitch,yaw,lat_deg,lon_deg,height_m" : "t,x,y,z,roll,pitch,yaw");
    for (const TimedPose& p : track) {
        recording::CsvRow row;
        row.Number(p.t);
        for (double v : p.pose.values) row.Number(v);
        if (frame) {
            const aircraft::Geodetic g = frame->ToGeodetic(p.pose.Translation());
            row.Number(g.latitude_deg).Number(g.longitude_deg).Number(g.height_m);
        }
        csv.Write(row);
    }
    csv.Close();
}

void RecordingDirectory::Append(const GantrySample& sample) {
    gantry_->Append(sample);
    if (gantry_->Rows() % kFlushEverySamples == 0) gantry_->Flush();
}

void RecordingDirectory::Finish(std::string_view status, const std::string& message,
                                std::size_t cycles, const SensorSummary& sensor,
                                const PlannedRun& plan, const std::string& stopped_by) {
    gantry_->Flush();
    Json run = Json::parse(run_json_);
    run["status"] = status;
    run["message"] = message;
    if (!stopped_by.empty()) run["stopped_by"] = stopped_by;
    run["cycles"] = cycles;
    run["sensor"] = {{"unit", sensor.unit.empty() ? "none" : sensor.unit},
                     {"type", sensor.type},
                     {"scans", sensor.scans_recorded},
                     {"crc_failures", sensor.crc_failures},
                     {"dropped_scans", sensor.dropped_scans},
                     {"garbage_bytes", sensor.garbage_bytes},
                     {"problem", sensor.problem}};
    if (!sensor.unit.empty()) {
        run["sensor"]["output"] = OutputJson(sensor.output);
        // Which ranges the scans could hold: beyond max_range (in the recording's units) the
        // unit said "above maximum", recorded as 0 like no return.
        const sensor::LmsMeasuringMode* mode = sensor::FindMeasuringMode(sensor.measuring_mode);
        run["sensor"]["measuring_mode"] = {{"code", sensor.measuring_mode},
                                           {"name", mode != nullptr ? mode->name : "unknown"},
                                           {"max_range", mode != nullptr ? mode->MaxRange() : 0}};
    }
    run["finished_utc"] = UtcNow();
    // Events: where the trajectory was clipped, and when the air changed.
    run["events"] = Json::array();
    for (const rig::LimitViolation& v : plan.violations) {
        run["events"].push_back({{"t", v.t}, {"kind", "clip"}, {"text", v.Describe()}});
    }
    for (const ObscurantChange& c : plan.obscurants) {
        const char* type = c.obscurant.type == ObscurantType::kNone      ? "none"
                           : c.obscurant.type == ObscurantType::kUniform ? "uniform"
                                                                         : "candle";
        Json event{{"t", c.t_s}, {"kind", "obscurant"}, {"type", type}};
        if (c.obscurant.type == ObscurantType::kUniform)
            event["visibility_m"] = c.obscurant.visibility_m;
        if (c.obscurant.type == ObscurantType::kCandle)
            event["candle_fraction"] = c.obscurant.candle_fraction;
        if (c.obscurant.downwash)
            event["downwash_half_angle_deg"] = c.obscurant.downwash->half_angle_deg;
        run["events"].push_back(event);
    }
    Json unknown;
    unknown["run"] = run;
    metadata_.unknown_json = unknown.dump();
    recording::WriteRecordingMetadata(dir_, metadata_);
    lock_->Release();
}

}  // namespace sistr::experiments
