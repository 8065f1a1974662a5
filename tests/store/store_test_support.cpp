#include "store_test_support.hpp"

#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <vector>

#include "shared_material.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "sistr/recording/scene.hpp"

namespace sistr::testing {

namespace fs = std::filesystem;

fs::path CopyIndependentRecording(const std::string& name, const fs::path& dir) {
    const fs::path to = dir / name;
    fs::copy(SharedPath("examples/independent/" + name), to, fs::copy_options::recursive);
    return to;
}

fs::path CopyStoredLog(const std::string& name, const fs::path& dir) {
    const fs::path to = dir / name;
    fs::copy(fs::path(SISTR_SOURCE_DIR) / "tests/regression" / name, to,
             fs::copy_options::recursive);
    fs::remove(to / "expected.json");  // sistr regress's, not part of the recording
    return to;
}

fs::path WriteProjectRecording(const fs::path& dir, unsigned seed, int gantry_rows, int scans) {
    fs::create_directories(dir);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> metres(0.0, 5.0);
    std::uniform_real_distribution<double> radians(-0.01, 0.01);
    recording::RecordingMetadata meta;
    meta.name = "project-written-" + std::to_string(seed);
    meta.scene_path = "scene.json";
    meta.notes = "seeded test recording";
    meta.unknown_json =
        R"({"run":{"experiment":"experiment.yaml","status":"completed","started_utc":)"
        R"("2026-12-12T10:00:00Z","seed":7},"lab":{"operator":"k","temps_c":[21.5,-0.0]}})";
    meta.sensor_unknown_json = R"({"serial":"LMS-0042","firmware":{"version":"02.10"}})";
    recording::WriteRecordingMetadata(dir, meta);

    recording::Scene scene;
    scene.boxes.push_back(
        {Eigen::Vector3d(1.0, 1.0, 0.0), Eigen::Vector3d(1.6, 2.2, 0.9), "plywood"});
    recording::WriteScene(dir / "scene.json", scene);
    std::ofstream(dir / "experiment.yaml") << "name: seeded\nkind: characterisation\n";

    recording::GantryCsvWriter gantry(dir / "gantry.csv");
    for (int i = 0; i < gantry_rows; ++i) {
        GantrySample s;
        s.t = i * 0.01 + (i == 3 ? 1e-17 : 0.0);
        for (int a = 0; a < kAxisCount; ++a) {
            s.commanded.values[a] = a < 3 ? metres(rng) : radians(rng);
            s.encoder.values[a] = s.commanded.values[a] + radians(rng) * 0.1;
        }
        if (i == 1) s.encoder.values[3] = -0.0;  // keeps its sign through the store
        if (i == 2) s.encoder.values[4] = std::numeric_limits<double>::denorm_min();
        if (i == 4) s.commanded.values[0] = 0.1 + 0.2;
        gantry.Append(s);
    }
    gantry.Flush();
    recording::ScansCsvWriter writer(dir / "scans.csv", 361);
    std::uniform_int_distribution<std::int32_t> range_mm(0, 8183);
    std::vector<std::int32_t> row(361);
    for (int s = 0; s < scans; ++s) {
        for (auto& r : row) r = range_mm(rng);
        writer.Append(0.0133 * s + 0.005, std::span<const std::int32_t>(row));
    }
    writer.Flush();
    return dir;
}

std::string FileBytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string MinimalMetadataJson(const std::string& name) {
    return R"({"format": "sistr-recording/1", "name": ")" + name +
           R"(", "sensor": {"model": "LMS200", "fov_deg": 180.0, "res_deg": 0.5, "units": "mm",)"
           R"( "max_range_m": 8.0, "mount": {"xyz": [0, 0, 0], "rpy": [0, 1.5707963267948966, 0]}}})";
}

}  // namespace sistr::testing
