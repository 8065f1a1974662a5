#include "sistr/recording/recording_metadata.hpp"

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "sistr/core/error.hpp"

namespace sistr::recording {
namespace {

using Json = nlohmann::ordered_json;

[[noreturn]] void Fail(const std::filesystem::path& file, const std::string& field,
                       const std::string& what) {
    throw Error(file.string() + ": field '" + field + "': " + what);
}

double NumberField(const Json& object, const std::string& key, const std::string& where,
                   const std::filesystem::path& file) {
    const auto it = object.find(key);
    if (it == object.end()) Fail(file, where + key, "missing (expected a number)");
    if (!it->is_number()) Fail(file, where + key, "expected a number, got " + it->dump());
    const double value = it->get<double>();
    if (!std::isfinite(value)) Fail(file, where + key, "expected a finite number");
    return value;
}

// An optional string field: `fallback` when absent, an error naming the field when it is there
// but not a string (nlohmann's own type_error would name neither file nor field).
std::string StringField(const Json& object, const std::string& key, const std::string& where,
                        const std::string& fallback, const std::filesystem::path& file) {
    const auto it = object.find(key);
    if (it == object.end()) return fallback;
    if (!it->is_string()) Fail(file, where + key, "expected a string, got " + it->dump());
    return it->get<std::string>();
}

std::array<double, 3> Triple(const Json& object, const std::string& key, const std::string& where,
                             const std::filesystem::path& file) {
    const auto it = object.find(key);
    if (it == object.end()) Fail(file, where + key, "missing (expected [a, b, c])");
    if (!it->is_array() || it->size() != 3) {
        Fail(file, where + key, "expected an array of 3 numbers, got " + it->dump());
    }
    std::array<double, 3> out{};
    for (std::size_t i = 0; i < 3; ++i) {
        if (!(*it)[i].is_number()) Fail(file, where + key, "expected numbers, got " + it->dump());
        out[i] = (*it)[i].get<double>();
    }
    return out;
}

SensorInfo ParseSensor(const Json& sensor, const std::filesystem::path& file, Json& unknown) {
    if (!sensor.is_object()) Fail(file, "sensor", "expected an object");
    SensorInfo info;
    info.model = StringField(sensor, "model", "sensor.", "LMS200", file);
    info.fov_deg = NumberField(sensor, "fov_deg", "sensor.", file);
    info.res_deg = NumberField(sensor, "res_deg", "sensor.", file);
    if (info.fov_deg <= 0.0 || info.fov_deg > 360.0) {
        Fail(file, "sensor.fov_deg", "expected (0, 360], got " + std::to_string(info.fov_deg));
    }
    const double beams = info.fov_deg / info.res_deg;
    if (info.res_deg <= 0.0 || std::abs(beams - std::round(beams)) > 1e-6) {
        Fail(file, "sensor.res_deg", "fov_deg / res_deg must be a whole number of steps");
    }
    const auto units = sensor.find("units");
    if (units == sensor.end() || !units->is_string()) {
        Fail(file, "sensor.units", "missing (expected \"mm\" or \"cm\")");
    }
    if (*units == "mm") {
        info.units = RangeUnit::kMillimetre;
    } else if (*units == "cm") {
        info.units = RangeUnit::kCentimetre;
    } else {
        Fail(file, "sensor.units", "expected \"mm\" or \"cm\", got " + units->dump());
    }
    info.max_range_m = NumberField(sensor, "max_range_m", "sensor.", file);
    const auto mount = sensor.find("mount");
    if (mount == sensor.end() || !mount->is_object()) {
        Fail(file, "sensor.mount", "missing (expected {\"xyz\": [..], \"rpy\": [..]})");
    }
    const auto xyz = Triple(*mount, "xyz", "sensor.mount.", file);
    const auto rpy = Triple(*mount, "rpy", "sensor.mount.", file);
    info.mount = Pose::FromXyzRpy(xyz[0], xyz[1], xyz[2], rpy[0], rpy[1], rpy[2]);
    for (const auto& [key, value] : sensor.items()) {
        if (key != "model" && key != "fov_deg" && key != "res_deg" && key != "units" &&
            key != "max_range_m" && key != "mount") {
            unknown[key] = value;
        }
    }
    return info;
}

}  // namespace

RecordingMetadata ReadRecordingMetadata(const std::filesystem::path& dir) {
    const std::filesystem::path file = dir / "recording.json";
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot open (is this a recording directory?)");
    const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    return ParseRecordingMetadata(text, file);
}

RecordingMetadata ParseRecordingMetadata(const std::string& json_text,
                                         const std::filesystem::path& file) {
    Json root;
    try {
        root = Json::parse(json_text);
    } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number too large
        throw Error(file.string() + ": not valid JSON: " + e.what());
    }
    if (!root.is_object()) Fail(file, "(top level)", "expected an object");
    const auto format = root.find("format");
    if (format == root.end() || *format != kRecordingFormat) {
        Fail(file, "format",
             "expected \"" + std::string(kRecordingFormat) + "\", got " +
                 (format == root.end() ? std::string("nothing") : format->dump()));
    }
    RecordingMetadata meta;
    meta.name = StringField(root, "name", "", "", file);
    meta.notes = StringField(root, "notes", "", "", file);
    const auto sensor = root.find("sensor");
    if (sensor == root.end()) Fail(file, "sensor", "missing");
    Json sensor_unknown = Json::object();
    meta.sensor = ParseSensor(*sensor, file, sensor_unknown);
    meta.sensor_unknown_json = sensor_unknown.dump();
    const auto scene = root.find("scene");
    if (scene != root.end() && !scene->is_null()) {
        if (scene->is_string()) {
            meta.scene_path = scene->get<std::string>();
        } else if (scene->is_object()) {
            meta.scene_inline_json = scene->dump();
        } else {
            Fail(file, "scene", "expected a path or a scene object, got " + scene->dump());
        }
    }
    Json unknown = Json::object();
    for (const auto& [key, value] : root.items()) {
        if (key != "format" && key != "name" && key != "sensor" && key != "scene" &&
            key != "notes") {
            unknown[key] = value;
        }
    }
    meta.unknown_json = unknown.dump();
    return meta;
}

void WriteRecordingMetadata(const std::filesystem::path& dir, const RecordingMetadata& meta) {
    Json root;
    root["format"] = kRecordingFormat;
    root["name"] = meta.name;
    Json sensor;
    sensor["model"] = meta.sensor.model;
    sensor["fov_deg"] = meta.sensor.fov_deg;
    sensor["res_deg"] = meta.sensor.res_deg;
    sensor["units"] = RangeUnitName(meta.sensor.units);
    sensor["max_range_m"] = meta.sensor.max_range_m;
    const Pose& m = meta.sensor.mount;
    sensor["mount"] = {{"xyz", {m[Axis::kX], m[Axis::kY], m[Axis::kZ]}},
                       {"rpy", {m[Axis::kRoll], m[Axis::kPitch], m[Axis::kYaw]}}};
    const Json sensor_unknown = Json::parse(meta.sensor_unknown_json);
    for (const auto& [key, value] : sensor_unknown.items()) sensor[key] = value;
    root["sensor"] = sensor;
    if (!meta.scene_path.empty()) {
        root["scene"] = meta.scene_path;
    } else if (!meta.scene_inline_json.empty()) {
        root["scene"] = Json::parse(meta.scene_inline_json);
    }
    root["notes"] = meta.notes;
    const Json unknown = Json::parse(meta.unknown_json);
    for (const auto& [key, value] : unknown.items()) root[key] = value;

    const std::filesystem::path file = dir / "recording.json";
    const std::filesystem::path tmp = dir / "recording.json.tmp";
    {
        std::ofstream out(tmp, std::ios::trunc);
        out << root.dump(2) << '\n';
        if (!out.flush()) throw Error(tmp.string() + ": cannot write");
    }
    std::filesystem::rename(tmp, file);
}

}  // namespace sistr::recording
