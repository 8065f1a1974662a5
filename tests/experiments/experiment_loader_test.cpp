#include <gtest/gtest.h>

#include "sistr/core/error.hpp"
#include "sistr/experiments/experiment.hpp"
#include "temp_dir.hpp"

namespace sistr::experiments {
namespace {

constexpr const char* kSweep = R"(name: s
kind: rig_sweep
path:
  start: {xyz: [1, 1, 2]}
  waypoints:
    - {xyz: [2, 1, 2], speed: 0.3}
)";

// Loads `yaml` and returns the error message ("" when it loads).
std::string LoadError(const std::string& yaml) {
    const sistr::testing::TempDir dir("loader");
    const auto file = dir.Write("experiment.yaml", yaml);
    try {
        LoadExperiment(file);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

void ExpectError(const std::string& yaml, const std::string& line, const std::string& fragment) {
    const std::string e = LoadError(yaml);
    EXPECT_NE(e.find("experiment.yaml:" + line + ":"), std::string::npos) << e;
    EXPECT_NE(e.find(fragment), std::string::npos) << e;
}

TEST(ExperimentLoader, ReadsTheShippedExamples) {
    for (const char* name : {"rig_sweep.yaml", "flight_urban.yaml"}) {
        const Experiment e =
            LoadExperiment(std::filesystem::path(SISTR_SOURCE_DIR) / "experiments/examples" / name);
        EXPECT_FALSE(e.name.empty()) << name;
    }
}

TEST(ExperimentLoader, ReadsASweepWithDegreesAndDefaults) {
    const sistr::testing::TempDir dir("loader-ok");
    const Experiment e = LoadExperiment(dir.Write(
        "e.yaml",
        std::string(kSweep) + "sensor: {mount: {xyz: [0, 0, 0.1], rpy_deg: [0, 90, 0]}}\n"));
    EXPECT_EQ(e.kind, ExperimentKind::kRigSweep);
    ASSERT_EQ(e.sweep.steps.size(), 1u);
    EXPECT_DOUBLE_EQ(e.sweep.steps[0].move.speed_mps, 0.3);
    EXPECT_NEAR(e.sensor.mount[Axis::kPitch], M_PI / 2, 1e-15);
    EXPECT_DOUBLE_EQ(e.sensor.mount[Axis::kZ], 0.1);
    EXPECT_FALSE(e.rig.endpoint.has_value());  // the built-in emulator
    EXPECT_EQ(e.rig.controller.rate_hz, 100.0);
}

TEST(ExperimentLoader, UnknownTopLevelKeyIsAnErrorWithItsLine) {
    ExpectError(std::string(kSweep) + "colour: blue\n", "7", "colour: unknown key");
}

TEST(ExperimentLoader, UnknownNestedKeyNamesItsPath) {
    ExpectError(
        "name: s\nkind: rig_sweep\npath:\n  start: {xyz: [1, 1, 2]}\n  waypoints:\n"
        "    - {xyz: [2, 1, 2], speed: 0.3, sped: 1}\n",
        "6", "path.waypoints[0].sped: unknown key");
}

TEST(ExperimentLoader, WrongTypeNamesTheExpectedForm) {
    ExpectError(
        "name: s\nkind: rig_sweep\npath:\n  start: {xyz: [1, 1, 2]}\n  waypoints:\n"
        "    - {xyz: [2, 1], speed: 0.3}\n",
        "6", "path.waypoints[0].xyz: expected a list of 3 numbers");
    ExpectError(
        "name: s\nkind: rig_sweep\npath:\n  start: {xyz: [1, 1, 2]}\n  waypoints:\n"
        "    - {xyz: [2, 1, 2], speed: fast}\n",
        "6", "path.waypoints[0].speed: expected a finite number, got 'fast'");
}

TEST(ExperimentLoader, MissingRequiredKeyIsNamed) {
    ExpectError("name: s\nkind: rig_sweep\npath:\n  waypoints: []\n", "4", "path.start: missing");
    ExpectError("kind: rig_sweep\n", "1", "name: missing");
}

TEST(ExperimentLoader, BadChoiceListsTheChoices) {
    ExpectError("name: s\nkind: hover\n", "2", "expected one of rig_sweep, flight, got 'hover'");
}

TEST(ExperimentLoader, SyntaxErrorNamesLineAndColumn) {
    const std::string e = LoadError("name: s\nkind: [rig_sweep\n");
    EXPECT_NE(e.find("experiment.yaml:"), std::string::npos) << e;
    EXPECT_NE(e.find("YAML syntax error"), std::string::npos) << e;
}

TEST(ExperimentLoader, SensorVariantMustBeAnLms200s) {
    ExpectError(std::string(kSweep) + "sensor:\n  fov_deg: 90\n", "8",
                "expected an LMS200 variant");
}

TEST(ExperimentLoader, RealRigNeedsHostAndPort) {
    ExpectError(std::string(kSweep) + "rig:\n  host: 10.0.0.5\n", "8", "rig.port: missing");
    ExpectError(std::string(kSweep) + "rig:\n  host: h\n  port: 70000\n", "9",
                "rig.port: expected 1-65535");
}

TEST(ExperimentLoader, RealRigRunsOnTheWallClock) {
    const sistr::testing::TempDir dir("loader-rig");
    const Experiment e = LoadExperiment(dir.Write(
        "e.yaml", std::string(kSweep) + "rig: {host: 192.0.2.7, port: 502, unit_id: 3}\n"));
    ASSERT_TRUE(e.rig.endpoint.has_value());
    EXPECT_EQ(e.rig.endpoint->unit_id, 3);
    EXPECT_EQ(e.rig.controller.clock, rig::ClockMode::kWall);
    EXPECT_FALSE(e.rig.controller.stepped_drives);
}

TEST(ExperimentLoader, ARealRigWithoutARegisterMapUsesTheDefaultMap) {
    const sistr::testing::TempDir dir("loader-rig-default-map");
    const Experiment e =
        LoadExperiment(dir.Write("e.yaml", std::string(kSweep) + "rig: {host: h, port: 502}\n"));
    ASSERT_TRUE(e.rig.endpoint.has_value());
    EXPECT_EQ(e.rig.endpoint->layout, rig::RegisterLayout{});
}

TEST(ExperimentLoader, ReadsTheRegisterMapOfARealRig) {
    const sistr::testing::TempDir dir("loader-rig-map");
    const Experiment e = LoadExperiment(dir.Write(
        "e.yaml", std::string(kSweep) + "rig:\n  host: h\n  port: 502\n  register_map:\n"
                                        "    command_base: 1000\n    status_base: 0x07D0\n"
                                        "    position_unit_m: 1.0e-5\n"));
    ASSERT_TRUE(e.rig.endpoint.has_value());
    EXPECT_EQ(e.rig.endpoint->layout.command_base, 1000);
    EXPECT_EQ(e.rig.endpoint->layout.status_base, 2000);  // hexadecimal as YAML writes it
    EXPECT_EQ(e.rig.endpoint->layout.position_unit, 1e-5);
}

TEST(ExperimentLoader, AnUnknownKeyInTheRegisterMapIsAnErrorWithItsLine) {
    ExpectError(std::string(kSweep) +
                    "rig:\n  host: h\n  port: 502\n  register_map:\n    command_base: 0\n"
                    "    status_bas: 256\n",
                "12", "rig.register_map.status_bas: unknown key");
}

TEST(ExperimentLoader, ARegisterMapWithoutHostIsAnError) {
    ExpectError(std::string(kSweep) + "rig:\n  rate_hz: 100\n  register_map: {command_base: 0}\n",
                "9", "rig.register_map: needs host and port");
}

TEST(ExperimentLoader, AnUnusableRegisterMapIsAnErrorAtTheOffendingKey) {
    const std::string rig = std::string(kSweep) + "rig:\n  host: h\n  port: 502\n  register_map:\n";
    ExpectError(rig + "    command_base: 256\n    status_base: 260\n", "12",
                "rig.register_map.status_base: 260 puts the status block 0x0104-0x0120 over");
    ExpectError(rig + "    command_base: 65530\n", "11",
                "rig.register_map.command_base: must lie in [0, 65515]");
    ExpectError(rig + "    command_base: -1\n", "11", "rig.register_map.command_base: expected");
    ExpectError(rig + "    status_base: 1.5\n", "11",
                "rig.register_map.status_base: expected a whole number");
    ExpectError(rig + "    position_unit_m: 1.0e-10\n", "11",
                "rig.register_map.position_unit_m: must be finite and >= 2.84e-09");
    ExpectError(rig + "    position_unit_m: 0\n", "11", "rig.register_map.position_unit_m");
}

TEST(ExperimentLoader, FlightModeListsMustMatch) {
    ExpectError(
        "name: f\nkind: flight\nflight:\n  mode: sticks\n  duration_s: 3\n  waypoints:\n"
        "    - {xyz: [1, 1, 2], speed: 1}\n",
        "6", "flight.waypoints: not used in mode sticks");
}

TEST(ExperimentLoader, StickTimesMustIncreaseAndInputsStayInRange) {
    ExpectError(
        "name: f\nkind: flight\nflight:\n  mode: sticks\n  duration_s: 3\n  sticks:\n"
        "    - {t: 0, collective: 0.5}\n    - {t: 0, collective: 0.6}\n",
        "8", "flight.sticks[1].t: times must increase");
    ExpectError(
        "name: f\nkind: flight\nflight:\n  mode: sticks\n  duration_s: 3\n  sticks:\n"
        "    - {t: 0, collective: 1.5}\n",
        "7", "flight.sticks[0].collective: expected [0, 1]");
}

TEST(ExperimentLoader, GeodeticWaypointsNeedAnOrigin) {
    ExpectError(
        "name: f\nkind: flight\nflight:\n  mode: waypoints\n  waypoints:\n"
        "    - {lla: [39.95, -75.18, 20], speed: 1}\n",
        "6", "lla positions need flight.geodetic_origin");
}

TEST(ExperimentLoader, GeodeticWaypointBecomesLocalMetres) {
    // 0.001 deg of latitude north of the origin is about 111 m (WGS84 meridian arc at 40 deg).
    const sistr::testing::TempDir dir("loader-lla");
    const Experiment e = LoadExperiment(
        dir.Write("e.yaml",
                  "name: f\nkind: flight\nflight:\n  mode: waypoints\n"
                  "  geodetic_origin: {lat_deg: 40.0, lon_deg: -75.0, height_m: 10}\n"
                  "  waypoints:\n    - {lla: [40.001, -75.0, 20], speed: 1}\n"));
    const Eigen::Vector3d p = e.flight.waypoints[0].position_m;
    EXPECT_NEAR(p.y(), 111.03, 0.05);
    EXPECT_NEAR(p.x(), 0.0, 1e-6);
    EXPECT_NEAR(p.z(), 10.0, 0.01);
}

}  // namespace
}  // namespace sistr::experiments

namespace sistr::experiments {
namespace {

TEST(ExperimentLoaderSensor, TheCharacterisationExamplesNameTheirSceneAndSmoke) {
    const auto dir = std::filesystem::path(SISTR_SOURCE_DIR) / "experiments/examples";
    const Experiment clear = LoadExperiment(dir / "characterisation_clear.yaml");
    ASSERT_TRUE(clear.scene_file.has_value());
    EXPECT_TRUE(std::filesystem::exists(*clear.scene_file));
    EXPECT_EQ(clear.obscurant.type, ObscurantType::kNone);
    EXPECT_EQ(clear.scan_count, 500);
    const Experiment smoke = LoadExperiment(dir / "characterisation_smoke.yaml");
    EXPECT_EQ(smoke.obscurant.type, ObscurantType::kUniform);
    EXPECT_DOUBLE_EQ(smoke.obscurant.visibility_m, 15.0);
    EXPECT_EQ(smoke.sensor_link.type, SensorLinkType::kEmulatedTcp);
}

TEST(ExperimentLoaderSensor, AMissingSceneFileIsNamed) {
    ExpectError(std::string(kSweep) + "scene: nowhere.json\n", "7", "scene: no such file");
}

TEST(ExperimentLoaderSensor, ASceneWithAnErrorNamesTheSceneFileTheFieldAndTheValue) {
    const sistr::testing::TempDir dir("loader-bad-scene");
    dir.Write("scene.json",
              R"({"format": "sistr-scene/1", "boxes": [{"min": [1, 1, 0], "max": [2, 0.5, 1]}]})");
    const auto file = dir.Write("e.yaml", std::string(kSweep) + "scene: scene.json\n");
    try {
        LoadExperiment(file);
        FAIL() << "expected an error";
    } catch (const Error& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("scene.json"), std::string::npos) << what;
        EXPECT_NE(what.find("boxes[0].max[1]"), std::string::npos) << what;
        EXPECT_NE(what.find("0.5"), std::string::npos) << what;
    }
}

TEST(ExperimentLoaderSensor, ObscurantKeysBelongToTheirType) {
    ExpectError(std::string(kSweep) +
                    "obscurant:\n  type: uniform\n  visibility_m: 15\n  position: [1, 1, 1]\n",
                "10", "obscurant.position: only for type candle");
    ExpectError(std::string(kSweep) + "obscurant:\n  type: uniform\n", "8",
                "obscurant.visibility_m: missing");
    ExpectError(std::string(kSweep) +
                    "obscurant:\n  type: candle\n  position: [1, 1, 1]\n  candle_fraction: 2\n",
                "10", "obscurant.candle_fraction: expected (0, 1]");
}

TEST(ExperimentLoaderSensor, TheBaudRateMustBeOneTheLms200Has) {
    ExpectError(std::string(kSweep) + "sensor:\n  baud: 115200\n", "8",
                "sensor.baud: expected 9600, 19200, 38400 or 500000");
}

TEST(ExperimentLoaderSensor, ARealSensorIsADeviceOrAnAddressAndSeesRealAir) {
    const sistr::testing::TempDir dir("loader-real-sensor");
    const Experiment e = LoadExperiment(
        dir.Write("e.yaml", std::string(kSweep) + "sensor: {device: /dev/ttyUSB0, baud: 38400}\n"));
    EXPECT_EQ(e.sensor_link.type, SensorLinkType::kSerialDevice);
    EXPECT_EQ(e.sensor_link.device, "/dev/ttyUSB0");
    EXPECT_EQ(e.sensor_link.baud, 38400);
    ExpectError(
        std::string(kSweep) +
            "sensor: {host: 192.0.2.9, port: 4001}\nobscurant: {type: uniform, visibility_m: 9}\n",
        "8", "obscurant: is simulated");
}

}  // namespace
}  // namespace sistr::experiments
