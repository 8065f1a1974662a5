#pragma once
// An operator's experiment, read and validated once from its YAML file (docs/experiments.md
// gives the schema). Two kinds: a direct gantry path (rig_sweep) and an aircraft-model flight
// mapped into the rig's workspace (flight).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sistr/aircraft_model/flight_plan.hpp"
#include "sistr/aircraft_model/geodetic_frame.hpp"
#include "sistr/recording/scene.hpp"
#include "sistr/recording/sensor_info.hpp"
#include "sistr/rig/gantry_controller.hpp"
#include "sistr/rig/workspace_mapping.hpp"
#include "sistr/sensor/lms_output_mode.hpp"

namespace sistr::experiments {

enum class ExperimentKind { kRigSweep, kFlight };

// Where the rig is: absent = the built-in emulator, started in-process on 127.0.0.1 with the
// default register map.
struct RigConfig {
    std::optional<rig::RigEndpoint> endpoint;  // host, port, unit id and the rig's register map
    rig::ControllerConfig controller;  // rate, clock, and the watchdog it sets on the drives
};

// Smoke, fog or dust in the enclosure (docs/obscurants.md has the physics).
enum class ObscurantType { kNone, kUniform, kCandle };

struct DownwashConfig {  // the rotor's downwash clears a cone beneath the carriage
    double half_angle_deg = 20.0;
    double clearing = 0.9;  // fraction of the obscurant removed on the cone's axis
};

struct ObscurantConfig {
    ObscurantType type = ObscurantType::kNone;
    double visibility_m = 15.0;  // kUniform: meteorological visibility (Koschmieder)
    std::optional<std::pair<Eigen::Vector3d, Eigen::Vector3d>>
        region;  // kUniform: a box; none = everywhere
    Eigen::Vector3d candle_position = Eigen::Vector3d::Zero();  // kCandle
    double ignite_s = 0.0;                                      // kCandle: run time of ignition
    double candle_fraction = 0.2;  // kCandle: fraction of a #3C candle burnt
    std::optional<DownwashConfig> downwash;
};

// A straight move of the carriage to `pose` (world frame) at `speed_mps` along the path
// (angular speed in rad/s for a pure rotation), then a hold.
struct SweepWaypoint {
    Pose pose;
    double speed_mps = 0.1;
    double hold_s = 0.0;
};

// A flight of the aircraft model flown as one step of a direct gantry path: the carriage moves
// straight to the mapped flight's first pose at approach_speed_mps, then plays the flight back.
struct FlightLeg {
    aircraft::FlightPlan plan;
    aircraft::FlightOptions options;
    rig::WorkspaceMapping mapping;  // scale and offset; clipping is the experiment's `clip`
    double approach_speed_mps = 0.2;
};

// One step of a direct gantry path, in the order they happen (repeats are expanded on reading).
struct SweepStep {
    enum class Kind {
        kMove,         // a straight move (SweepWaypoint, with its hold)
        kHold,         // stay put for hold_s
        kObscurant,    // from this step's time on, this obscurant (a candle lights then)
        kRecordScans,  // stay put while the LMS200 takes `scans` scans
        kFly,          // fly the aircraft model's plan (flight), mapped into the workspace
    };
    Kind kind = Kind::kMove;
    SweepWaypoint move;
    double hold_s = 0.0;
    ObscurantConfig obscurant;
    int scans = 0;
    FlightLeg flight;
};

struct SweepPath {
    Pose start;
    double acceleration_mps2 = 0.5;  // along the path, for starting and stopping each leg
    double initial_hold_s = 0.0;
    std::vector<SweepStep> steps;
};

// How the LMS200 is reached. Emulated (the default): the built-in emulator, in-process, over a
// loopback TCP connection or a pseudo-terminal, through the same logger a real unit gets.
enum class SensorLinkType { kEmulatedTcp, kEmulatedPty, kSerialDevice, kTcp };

struct SensorLink {
    SensorLinkType type = SensorLinkType::kEmulatedTcp;
    std::string device;  // kSerialDevice: e.g. /dev/ttyUSB0
    std::string host;    // kTcp: a serial-to-Ethernet converter
    int port = 0;
    int baud = 500000;  // 9600, 19200, 38400 or 500000
    bool link_given =
        false;  // the file chose the emulator's link: insist on it even with a real rig
    sensor::LmsOutput output;  // the measured-value mode the logger asks for
    // The measuring mode the logger sets (sensor.measuring_mode: 8m 0x00, 16m 0x04, 32m 0x06);
    // nullopt: the unit's own (the emulator starts in 8 m mode).
    std::optional<std::uint8_t> measuring_mode;
};

struct Experiment {
    std::filesystem::path file;
    std::string name;
    ExperimentKind kind = ExperimentKind::kRigSweep;
    std::uint64_t seed = 1;
    std::string notes;
    recording::SensorInfo sensor;
    SensorLink sensor_link;
    // The scene (spec section 4): its file, resolved against the experiment file's folder, and
    // its contents, read and checked when the experiment is loaded; none: the floor alone. Only
    // the simulated sensor sees it; the recording keeps a copy.
    std::optional<std::filesystem::path> scene_file;
    recording::Scene scene;
    ObscurantConfig obscurant;
    std::optional<int> scan_count;  // record this many scans, then no more
    RigConfig rig;
    rig::WorkspaceMapping mapping;  // flights: scale/offset/clip; sweeps: clip only
    SweepPath sweep;                // kRigSweep
    aircraft::FlightPlan flight;    // kFlight
    aircraft::FlightOptions flight_options;
    // The aircraft's activation point: flights may give waypoints as lla, and the run reports the
    // aircraft's geodetic track.
    std::optional<aircraft::Geodetic> geodetic_origin;
};

// Reads FILE. Throws sistr::Error naming file, line, key and the expected form; unknown keys
// are errors.
Experiment LoadExperiment(const std::filesystem::path& file);

std::string_view ExperimentKindName(ExperimentKind kind);

}  // namespace sistr::experiments
