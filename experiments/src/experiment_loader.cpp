// An experiment file's top level and its sweep path (the other sections have files of their
// own: experiment_sections.hpp, rig_section.hpp).
#include <cmath>
#include <system_error>

#include "experiment_sections.hpp"
#include "rig_section.hpp"
#include "sistr/core/error.hpp"
#include "sistr/experiments/experiment.hpp"

namespace sistr::experiments {

std::string_view ExperimentKindName(ExperimentKind kind) {
    return kind == ExperimentKind::kRigSweep ? "rig_sweep" : "flight";
}

Experiment LoadExperiment(const std::filesystem::path& file) {
    const YamlFields y(file);
    return ReadExperiment(y, y.Load());
}

Experiment ReadExperiment(const YamlFields& y, const YAML::Node& root) {
    const std::filesystem::path& file = y.File();
    y.ExpectMap(root, "",
                {"name", "kind", "seed", "notes", "sensor", "rig", "clip", "path", "flight",
                 "mapping", "scene", "obscurant", "scans"});
    Experiment e;
    e.file = file;
    e.name = y.String(y.Required(root, "", "name"), "name");
    const std::string kind =
        y.Choice(y.Required(root, "", "kind"), "kind", {"rig_sweep", "flight"});
    e.kind = kind == "rig_sweep" ? ExperimentKind::kRigSweep : ExperimentKind::kFlight;
    if (root["seed"]) {
        const long long seed = y.Integer(root["seed"], "seed");
        if (seed < 0) y.Fail(root["seed"], "seed", "expected a whole number >= 0");
        e.seed = static_cast<std::uint64_t>(seed);
    }
    if (root["notes"]) e.notes = y.String(root["notes"], "notes");
    if (root["sensor"]) {
        e.sensor = ReadSensor(y, root["sensor"]);
        e.sensor_link = ReadSensorLink(y, root["sensor"]);
        const std::string problem = sensor::OutputProblem(
            e.sensor_link.output,
            sensor::LmsVariant::FromDegrees(e.sensor.fov_deg, e.sensor.res_deg, true));
        if (!problem.empty()) {
            // Named at the key that asks for it: a sample count is the mean's, else the range.
            const auto& out = e.sensor_link.output;
            const bool samples_wrong = out.Mean() && (out.samples < sensor::kLmsMinMeanSamples ||
                                                      out.samples > sensor::kLmsMaxMeanSamples);
            const char* key = samples_wrong ? "mean" : "subrange";
            y.Fail(root["sensor"][key], std::string("sensor.") + key,
                   "the LMS200 refuses " + problem);
        }
    }
    if (root["scene"]) {
        std::filesystem::path scene = y.String(root["scene"], "scene");
        if (scene.is_relative()) scene = file.parent_path() / scene;
        std::error_code error;  // a name the OS refuses (too long, say) is no such file either
        if (!std::filesystem::is_regular_file(scene, error)) {
            y.Fail(root["scene"], "scene", "no such file " + scene.string());
        }
        e.scene_file = scene;
        e.scene = recording::ReadScene(scene);  // errors name the scene file and the field
    }
    if (root["obscurant"]) e.obscurant = ReadObscurant(y, root["obscurant"]);
    if (root["scans"]) {
        const long long scans = y.Integer(root["scans"], "scans");
        if (scans < 1) y.Fail(root["scans"], "scans", "expected a whole number >= 1");
        e.scan_count = static_cast<int>(scans);
    }
    const bool real_sensor = e.sensor_link.type == SensorLinkType::kSerialDevice ||
                             e.sensor_link.type == SensorLinkType::kTcp;
    if (real_sensor && root["obscurant"]) {
        y.Fail(y.KeyOf(root, "obscurant"), "obscurant",
               "is simulated: a real LMS200 sees the real air");
    }
    if (root["rig"]) e.rig = ReadRig(y, root["rig"]);
    if (root["clip"]) e.mapping.clip = y.Boolean(root["clip"], "clip");
    if (e.kind == ExperimentKind::kRigSweep) {
        for (const char* key : {"flight", "mapping"}) {
            if (root[key])
                y.Fail(y.KeyOf(root, key), key, "not used by kind rig_sweep (give path)");
        }
        e.sweep = ReadSweep(y, y.Required(root, "", "path"));
    } else {
        if (root["path"])
            y.Fail(y.KeyOf(root, "path"), "path", "not used by kind flight (give flight)");
        ReadFlight(y, y.Required(root, "", "flight"), "flight", e);
        if (root["mapping"]) ReadMapping(y, root["mapping"], "mapping", e.mapping);
    }
    return e;
}

}  // namespace sistr::experiments
