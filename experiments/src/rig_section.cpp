#include "rig_section.hpp"

#include <string>

namespace sistr::experiments {
namespace {

constexpr const char* kRegisterMap = "rig.register_map";

// A block's base address: a whole number of the 16-bit address space (RegisterLayout::Check
// then sees that the whole block fits).
void ReadBase(const YamlFields& y, const YAML::Node& node, const char* key, int& base) {
    if (!node[key]) return;
    const std::string where = std::string(kRegisterMap) + "." + key;
    const long long value = y.Integer(node[key], where);
    if (value < 0 || value > 0xFFFF) y.Fail(node[key], where, "expected an address 0-65535");
    base = static_cast<int>(value);
}

}  // namespace

rig::RegisterLayout ReadRegisterMap(const YamlFields& y, const YAML::Node& node) {
    y.ExpectMap(node, kRegisterMap, {"command_base", "status_base", "position_unit_m"});
    rig::RegisterLayout layout;
    ReadBase(y, node, "command_base", layout.command_base);
    ReadBase(y, node, "status_base", layout.status_base);
    if (node["position_unit_m"]) {
        layout.position_unit = y.PositiveNumber(node["position_unit_m"],
                                                std::string(kRegisterMap) + ".position_unit_m");
    }
    if (const auto error = layout.Check()) {
        const std::string key =
            error->field == "position_unit" ? "position_unit_m" : std::string(error->field);
        y.Fail(node[key] ? node[key] : node, std::string(kRegisterMap) + "." + key, error->reason);
    }
    return layout;
}

RigConfig ReadRig(const YamlFields& y, const YAML::Node& node) {
    y.ExpectMap(
        node, "rig",
        {"host", "port", "unit_id", "timeout_s", "register_map", "clock", "rate_hz", "watchdog_s"});
    RigConfig rig;
    if (node["host"] || node["port"]) {
        rig::RigEndpoint endpoint;
        endpoint.host = y.String(y.Required(node, "rig", "host"), "rig.host");
        const long long port = y.Integer(y.Required(node, "rig", "port"), "rig.port");
        if (port < 1 || port > 65535) y.Fail(node["port"], "rig.port", "expected 1-65535");
        endpoint.port = static_cast<int>(port);
        if (node["unit_id"]) {
            const long long unit = y.Integer(node["unit_id"], "rig.unit_id");
            if (unit < 0 || unit > 247) y.Fail(node["unit_id"], "rig.unit_id", "expected 0-247");
            endpoint.unit_id = static_cast<int>(unit);
        }
        if (node["timeout_s"])
            endpoint.response_timeout_s = y.PositiveNumber(node["timeout_s"], "rig.timeout_s");
        if (node["register_map"]) endpoint.layout = ReadRegisterMap(y, node["register_map"]);
        rig.endpoint = endpoint;
        // A real rig runs on its own time: pace by the wall clock and do not step its drives.
        rig.controller.clock = rig::ClockMode::kWall;
        rig.controller.stepped_drives = false;
    } else if (node["unit_id"] || node["timeout_s"]) {
        y.Fail(node, "rig", "unit_id and timeout_s need host and port (a real rig)");
    } else if (node["register_map"]) {
        y.Fail(y.KeyOf(node, "register_map"), "rig.register_map",
               "needs host and port (a real rig): the built-in emulator serves the default map");
    }
    if (node["clock"]) {
        rig.controller.clock =
            y.Choice(node["clock"], "rig.clock", {"wall", "accelerated"}) == "wall"
                ? rig::ClockMode::kWall
                : rig::ClockMode::kAccelerated;
        if (rig.endpoint && rig.controller.clock == rig::ClockMode::kAccelerated) {
            y.Fail(node["clock"], "rig.clock", "a real rig runs on the wall clock only");
        }
    }
    if (node["rate_hz"]) {
        rig.controller.rate_hz = y.PositiveNumber(node["rate_hz"], "rig.rate_hz");
        if (rig.controller.rate_hz > 2000.0)
            y.Fail(node["rate_hz"], "rig.rate_hz", "expected <= 2000");
    }
    if (node["watchdog_s"]) {
        rig.controller.watchdog_s = y.PositiveNumber(node["watchdog_s"], "rig.watchdog_s");
        if (rig.controller.watchdog_s < 2.0 / rig.controller.rate_hz ||
            rig.controller.watchdog_s > 65.0) {
            y.Fail(node["watchdog_s"], "rig.watchdog_s", "expected two loop periods to 65 s");
        }
    }
    return rig;
}

}  // namespace sistr::experiments
