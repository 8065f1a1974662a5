#include <algorithm>
#include <nlohmann/json.hpp>

#include "sistr/console/console_status.hpp"
#include "sistr/core/axis.hpp"

namespace sistr::console {
namespace {

nlohmann::ordered_json PoseJson(const Pose& pose) {
    nlohmann::ordered_json json;
    for (Axis axis : kAllAxes) json[std::string(AxisName(axis))] = pose[axis];
    return json;
}

}  // namespace

std::string StatusJson(const ConsoleStatus& status) {
    nlohmann::ordered_json json;
    json["run"] = status.run;
    json["state"] = status.state;
    json["t"] = nullptr;
    json["progress"] = nullptr;
    json["pose"] = nullptr;
    if (status.frame) {
        const ConsoleFrame& f = *status.frame;
        json["t"] = f.sample.t;
        json["progress"] = f.total_s > 0.0 ? std::clamp(f.sample.t / f.total_s, 0.0, 1.0) : 1.0;
        json["pose"] = {{"commanded", PoseJson(f.sample.commanded)},
                        {"encoder", PoseJson(f.sample.encoder)}};
    }
    json["last_event"] = nullptr;
    if (status.last_event)
        json["last_event"] = {{"t", status.last_event->t_s}, {"text", status.last_event->text}};
    json["frames_dropped"] = status.frames_dropped;
    json["sequence"] = status.sequence;
    return json.dump();
}

}  // namespace sistr::console
