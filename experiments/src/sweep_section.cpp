// The `path` section of a rig_sweep: the start, then a list of steps: straight moves, holds,
// obscurant changes, scan counts to record, flights of the aircraft model, and repeats of nested
// steps.
#include "experiment_sections.hpp"

namespace sistr::experiments {
namespace {

// A repeat may nest; this bounds what one file can expand into.
constexpr std::size_t kMaxSteps = 100000;

void ReadSteps(const YamlFields& y, const YAML::Node& list, const std::string& where,
               std::vector<SweepStep>& out) {
    y.ExpectSequence(list, where);
    for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string at = where + "[" + std::to_string(i) + "]";
        const YAML::Node w = list[i];
        if (!w.IsMap())
            y.Fail(w, at,
                   "expected a step: {xyz, speed[, hold_s]}, {hold_s}, {obscurant}, {scans}, "
                   "{fly[, mapping, speed]} or {repeat, steps}");
        SweepStep step;
        if (w["xyz"]) {
            step.kind = SweepStep::Kind::kMove;
            step.move.pose = y.PoseOf(w, at, {"speed", "hold_s"});
            step.move.speed_mps = y.PositiveNumber(y.Required(w, at, "speed"), at + ".speed");
            if (w["hold_s"]) {
                step.move.hold_s = y.Number(w["hold_s"], at + ".hold_s");
                if (step.move.hold_s < 0) y.Fail(w["hold_s"], at + ".hold_s", "expected >= 0");
            }
        } else if (w["repeat"]) {
            y.ExpectMap(w, at, {"repeat", "steps"});
            const long long times = y.Integer(w["repeat"], at + ".repeat");
            if (times < 1 || times > 10000) y.Fail(w["repeat"], at + ".repeat", "expected 1-10000");
            std::vector<SweepStep> body;
            ReadSteps(y, y.Required(w, at, "steps"), at + ".steps", body);
            for (long long r = 0; r < times; ++r) {
                out.insert(out.end(), body.begin(), body.end());
                if (out.size() > kMaxSteps) y.Fail(w, at, "expands into more than 100000 steps");
            }
            continue;
        } else if (w["fly"]) {
            y.ExpectMap(w, at, {"fly", "mapping", "speed"});
            step.kind = SweepStep::Kind::kFly;
            Experiment flight;  // ReadFlight fills the flight fields of an experiment
            ReadFlight(y, w["fly"], at + ".fly", flight);
            step.flight.plan = flight.flight;
            step.flight.options = flight.flight_options;
            if (w["mapping"]) ReadMapping(y, w["mapping"], at + ".mapping", step.flight.mapping);
            if (w["speed"])
                step.flight.approach_speed_mps = y.PositiveNumber(w["speed"], at + ".speed");
        } else if (w["obscurant"]) {
            y.ExpectMap(w, at, {"obscurant"});
            step.kind = SweepStep::Kind::kObscurant;
            step.obscurant = ReadObscurant(y, w["obscurant"]);
        } else if (w["scans"]) {
            y.ExpectMap(w, at, {"scans"});
            step.kind = SweepStep::Kind::kRecordScans;
            const long long scans = y.Integer(w["scans"], at + ".scans");
            if (scans < 1 || scans > 10000000)
                y.Fail(w["scans"], at + ".scans", "expected 1-10000000");
            step.scans = static_cast<int>(scans);
        } else if (w["hold_s"]) {
            y.ExpectMap(w, at, {"hold_s"});
            step.kind = SweepStep::Kind::kHold;
            step.hold_s = y.Number(w["hold_s"], at + ".hold_s");
            if (!(step.hold_s > 0)) y.Fail(w["hold_s"], at + ".hold_s", "expected > 0");
        } else {
            y.ExpectMap(w, at,
                        {"xyz", "rpy", "rpy_deg", "speed", "hold_s", "obscurant", "scans", "fly",
                         "mapping", "repeat", "steps"});
            y.Fail(w, at,
                   "expected a step: {xyz, speed[, hold_s]}, {hold_s}, {obscurant}, {scans}, "
                   "{fly[, mapping, speed]} or {repeat, steps}");
        }
        out.push_back(step);
    }
}

}  // namespace

SweepPath ReadSweep(const YamlFields& y, const YAML::Node& node) {
    y.ExpectMap(node, "path", {"start", "acceleration", "hold_s", "waypoints"});
    SweepPath path;
    path.start = y.PoseOf(y.Required(node, "path", "start"), "path.start");
    if (node["acceleration"])
        path.acceleration_mps2 = y.PositiveNumber(node["acceleration"], "path.acceleration");
    if (node["hold_s"]) path.initial_hold_s = y.Number(node["hold_s"], "path.hold_s");
    const YAML::Node steps = y.Required(node, "path", "waypoints");
    ReadSteps(y, steps, "path.waypoints", path.steps);
    if (path.steps.empty() && !(path.initial_hold_s > 0.0)) {
        y.Fail(steps, "path.waypoints",
               "expected at least one waypoint (or a hold_s > 0 at the start)");
    }
    return path;
}

}  // namespace sistr::experiments
