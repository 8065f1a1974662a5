// The flight and mapping sections of an experiment file.
#include <cmath>

#include "experiment_sections.hpp"
#include "sistr/aircraft_model/geodetic_frame.hpp"

namespace sistr::experiments {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

aircraft::Geodetic ReadGeodetic(const YamlFields& y, const YAML::Node& node,
                                const std::string& where) {
    y.ExpectMap(node, where, {"lat_deg", "lon_deg", "height_m"});
    aircraft::Geodetic p;
    p.latitude_deg = y.Number(y.Required(node, where, "lat_deg"), where + ".lat_deg");
    p.longitude_deg = y.Number(y.Required(node, where, "lon_deg"), where + ".lon_deg");
    p.height_m = y.NumberOr(node, where, "height_m", 0.0);
    if (std::abs(p.latitude_deg) > 90.0)
        y.Fail(node["lat_deg"], where + ".lat_deg", "expected [-90, 90]");
    if (std::abs(p.longitude_deg) > 180.0)
        y.Fail(node["lon_deg"], where + ".lon_deg", "expected [-180, 180]");
    return p;
}

// A waypoint position as local xyz, or as lla converted through the activation point.
Eigen::Vector3d ReadPosition(const YamlFields& y, const YAML::Node& w, const std::string& where,
                             const std::optional<aircraft::Geodetic>& origin) {
    if (w["xyz"] && w["lla"]) y.Fail(w, where, "give the position once, as xyz or lla");
    if (w["lla"]) {
        if (!origin) y.Fail(w["lla"], where + ".lla", "lla positions need flight.geodetic_origin");
        const Eigen::Vector3d lla = y.Vector3(w["lla"], where + ".lla");
        const aircraft::GeodeticFrame frame(*origin);
        return frame.ToLocal(aircraft::Geodetic{lla.x(), lla.y(), lla.z()});
    }
    return y.Vector3(y.Required(w, where, "xyz"), where + ".xyz");
}

}  // namespace

void ReadFlight(const YamlFields& y, const YAML::Node& node, const std::string& at, Experiment& e) {
    y.ExpectMap(node, at,
                {"mode", "start", "geodetic_origin", "waypoints", "sticks", "velocities",
                 "duration_s", "integration_step_s", "output_period_s"});
    aircraft::FlightPlan& plan = e.flight;
    const std::string mode =
        y.Choice(y.Required(node, at, "mode"), at + ".mode", {"waypoints", "sticks", "velocities"});
    plan.mode = mode == "waypoints" ? aircraft::FlightMode::kWaypoints
                : mode == "sticks"  ? aircraft::FlightMode::kSticks
                                    : aircraft::FlightMode::kVelocities;
    if (node["geodetic_origin"]) {
        e.geodetic_origin = ReadGeodetic(y, node["geodetic_origin"], at + ".geodetic_origin");
    }
    if (node["start"]) {
        const YAML::Node s = node["start"];
        y.ExpectMap(s, at + ".start", {"xyz", "lla", "yaw_deg"});
        plan.start_position_m = ReadPosition(y, s, at + ".start", e.geodetic_origin);
        plan.start_yaw_rad = y.NumberOr(s, at + ".start", "yaw_deg", 0.0) * kDegToRad;
    }
    if (node["duration_s"])
        plan.duration_s = y.PositiveNumber(node["duration_s"], at + ".duration_s");
    if (node["integration_step_s"]) {
        e.flight_options.integration_step_s =
            y.PositiveNumber(node["integration_step_s"], at + ".integration_step_s");
    }
    if (node["output_period_s"]) {
        e.flight_options.output_period_s =
            y.PositiveNumber(node["output_period_s"], at + ".output_period_s");
    }
    const char* list_key = mode == "waypoints" ? "waypoints"
                           : mode == "sticks"  ? "sticks"
                                               : "velocities";
    for (const char* other : {"waypoints", "sticks", "velocities"}) {
        if (std::string(other) != list_key && node[other]) {
            y.Fail(y.KeyOf(node, other), (at + ".") + other,
                   "not used in mode " + mode + " (give " + at + "." + list_key + ")");
        }
    }
    const YAML::Node list = y.Required(node, at, list_key);
    y.ExpectSequence(list, (at + ".") + list_key);
    if (list.size() == 0) y.Fail(list, (at + ".") + list_key, "expected at least one entry");
    if (mode != "waypoints" && !node["duration_s"]) {
        y.Fail(node, at + ".duration_s", "missing (required in mode " + mode + ")");
    }
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string where = (at + ".") + list_key + "[" + std::to_string(i) + "]";
        const YAML::Node w = list[i];
        if (mode == "waypoints") {
            y.ExpectMap(w, where, {"xyz", "lla", "yaw_deg", "speed", "hold_s"});
            aircraft::Waypoint waypoint;
            waypoint.position_m = ReadPosition(y, w, where, e.geodetic_origin);
            waypoint.yaw_rad = y.NumberOr(w, where, "yaw_deg", 0.0) * kDegToRad;
            waypoint.speed_mps = y.PositiveNumber(y.Required(w, where, "speed"), where + ".speed");
            waypoint.hold_s = y.NumberOr(w, where, "hold_s", 0.0);
            if (waypoint.hold_s < 0) y.Fail(w["hold_s"], where + ".hold_s", "expected >= 0");
            plan.waypoints.push_back(waypoint);
        } else if (mode == "sticks") {
            y.ExpectMap(w, where, {"t", "collective", "cyclic_lon", "cyclic_lat", "pedal"});
            aircraft::StickStep step;
            step.t = y.Number(y.Required(w, where, "t"), where + ".t");
            step.inputs.collective =
                y.Number(y.Required(w, where, "collective"), where + ".collective");
            step.inputs.cyclic_lon = y.NumberOr(w, where, "cyclic_lon", 0.0);
            step.inputs.cyclic_lat = y.NumberOr(w, where, "cyclic_lat", 0.0);
            step.inputs.pedal = y.NumberOr(w, where, "pedal", 0.0);
            if (step.inputs.collective < 0 || step.inputs.collective > 1) {
                y.Fail(w["collective"], where + ".collective", "expected [0, 1]");
            }
            for (const char* key : {"cyclic_lon", "cyclic_lat", "pedal"}) {
                if (w[key] && std::abs(y.Number(w[key], where + "." + key)) > 1.0) {
                    y.Fail(w[key], where + "." + key, "expected [-1, 1]");
                }
            }
            if (!plan.sticks.empty() && !(step.t > plan.sticks.back().t)) {
                y.Fail(w["t"], where + ".t", "times must increase");
            }
            plan.sticks.push_back(step);
        } else {
            y.ExpectMap(w, where, {"t", "velocity", "yaw_rate_deg_s"});
            aircraft::VelocityCommand command;
            command.t = y.Number(y.Required(w, where, "t"), where + ".t");
            command.velocity_mps = y.Vector3(y.Required(w, where, "velocity"), where + ".velocity");
            command.yaw_rate_radps = y.NumberOr(w, where, "yaw_rate_deg_s", 0.0) * kDegToRad;
            if (!plan.velocities.empty() && !(command.t > plan.velocities.back().t)) {
                y.Fail(w["t"], where + ".t", "times must increase");
            }
            plan.velocities.push_back(command);
        }
    }
}

void ReadMapping(const YamlFields& y, const YAML::Node& node, const std::string& at,
                 rig::WorkspaceMapping& mapping) {
    y.ExpectMap(node, at, {"scale", "offset"});
    if (node["scale"]) mapping.scale = y.PositiveNumber(node["scale"], at + ".scale");
    if (node["offset"]) mapping.offset = y.PoseOf(node["offset"], at + ".offset");
}

}  // namespace sistr::experiments
