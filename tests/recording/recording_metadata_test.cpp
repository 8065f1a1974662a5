#include "sistr/recording/recording_metadata.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "shared_material.hpp"
#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::recording {
namespace {

namespace fs = std::filesystem;

// Conformance: recording.json as an independent implementation of the spec wrote it.
TEST(RecordingMetadata, ReadsTheIndependentImplementationsRecording) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-boxes-x/recording.json");
    const RecordingMetadata meta =
        ReadRecordingMetadata(sistr::testing::SharedPath("examples/independent/null-boxes-x"));
    EXPECT_EQ(meta.name, "independent-null-boxes-x");
    EXPECT_EQ(meta.sensor.BeamCount(), 361);
    EXPECT_EQ(meta.sensor.units, RangeUnit::kMillimetre);
    EXPECT_NEAR(meta.sensor.mount[Axis::kPitch], M_PI / 2, 1e-15);
    EXPECT_EQ(meta.scene_path, "scene.json");
}

TEST(RecordingMetadata, MiddleBeamOfTheDefaultVariantLooksAlongSensorX) {
    SensorInfo info;
    const Eigen::Vector3d d = info.BeamDirection(180);
    EXPECT_NEAR(d.x(), 1.0, 1e-12);
    EXPECT_NEAR(info.BeamDirection(0).y(), -1.0, 1e-12);  // beam 0 looks right (-y of S)
}

TEST(RecordingMetadata, KeepsUnknownKeysOnRewrite) {
    const sistr::testing::TempDir tmp("unknown-keys");
    const fs::path dir = tmp.Path();
    std::ofstream(dir / "recording.json") << R"({"format": "sistr-recording/1", "name": "n",
      "sensor": {"model": "LMS200", "fov_deg": 100, "res_deg": 0.25, "units": "cm",
                 "max_range_m": 80, "mount": {"xyz": [0, 0, 0.1], "rpy": [0, 0, 0]},
                 "serial": "LMS-42"},
      "scene": {"format": "sistr-scene/1", "floor_z": 0.0},
      "notes": "x", "lab": {"operator": "kws", "room": 3}})";
    RecordingMetadata meta = ReadRecordingMetadata(dir);
    EXPECT_EQ(meta.sensor.BeamCount(), 401);
    EXPECT_FALSE(meta.scene_inline_json.empty());
    WriteRecordingMetadata(dir, meta);
    const RecordingMetadata again = ReadRecordingMetadata(dir);
    EXPECT_EQ(again.unknown_json, R"({"lab":{"operator":"kws","room":3}})");
    EXPECT_EQ(again.sensor_unknown_json, R"({"serial":"LMS-42"})");
    EXPECT_EQ(again.scene_inline_json, meta.scene_inline_json);
}

TEST(RecordingMetadata, NamesTheMissingField) {
    const sistr::testing::TempDir tmp("missing-field");
    const fs::path dir = tmp.Path();
    std::ofstream(dir / "recording.json") << R"({"format": "sistr-recording/1",
      "sensor": {"fov_deg": 180, "res_deg": 0.5, "max_range_m": 8, "mount": {"xyz": [0,0,0], "rpy": [0,0,0]}}})";
    try {
        ReadRecordingMetadata(dir);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("sensor.units"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("recording.json"), std::string::npos) << e.what();
    }
}

TEST(RecordingMetadata, RejectsAnotherFormat) {
    const sistr::testing::TempDir tmp("format");
    const fs::path dir = tmp.Path();
    std::ofstream(dir / "recording.json") << R"({"format": "sistr-recording/2"})";
    EXPECT_THROW(ReadRecordingMetadata(dir), Error);
}

}  // namespace
}  // namespace sistr::recording
