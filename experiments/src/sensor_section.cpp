// The sensor and obscurant sections of an experiment file.
#include <cmath>

#include "experiment_sections.hpp"
#include "sistr/core/error.hpp"

namespace sistr::experiments {
namespace {

// sensor.measuring_mode: the modes with field flags of each range (lms_measuring_mode.hpp).
std::optional<std::uint8_t> ReadMeasuringMode(const YamlFields& y, const YAML::Node& node) {
    if (!node["measuring_mode"]) return std::nullopt;
    const std::string mode =
        y.Choice(node["measuring_mode"], "sensor.measuring_mode", {"8m", "16m", "32m"});
    return mode == "8m"    ? std::uint8_t{0x00}
           : mode == "16m" ? std::uint8_t{0x04}
                           : std::uint8_t{0x06};
}

}  // namespace

SensorLink ReadSensorLink(const YamlFields& y, const YAML::Node& node) {
    SensorLink link;
    if (node["device"] && (node["host"] || node["port"])) {
        y.Fail(node, "sensor", "give a real LMS200 as device or as host and port, not both");
    }
    if (node["device"]) {
        link.type = SensorLinkType::kSerialDevice;
        link.device = y.String(node["device"], "sensor.device");
    } else if (node["host"] || node["port"]) {
        link.type = SensorLinkType::kTcp;
        link.host = y.String(y.Required(node, "sensor", "host"), "sensor.host");
        const long long port = y.Integer(y.Required(node, "sensor", "port"), "sensor.port");
        if (port < 1 || port > 65535) y.Fail(node["port"], "sensor.port", "expected 1-65535");
        link.port = static_cast<int>(port);
    }
    if (node["link"]) {
        if (link.type == SensorLinkType::kSerialDevice || link.type == SensorLinkType::kTcp) {
            y.Fail(y.KeyOf(node, "link"), "sensor.link",
                   "chooses the emulator's link; a real unit has device or host/port");
        }
        link.link_given = true;
        link.type = y.Choice(node["link"], "sensor.link", {"tcp", "pty"}) == "tcp"
                        ? SensorLinkType::kEmulatedTcp
                        : SensorLinkType::kEmulatedPty;
    }
    if (node["baud"]) {
        const long long baud = y.Integer(node["baud"], "sensor.baud");
        if (baud != 9600 && baud != 19200 && baud != 38400 && baud != 500000) {
            y.Fail(node["baud"], "sensor.baud",
                   "expected 9600, 19200, 38400 or 500000 (the LMS200's rates)");
        }
        link.baud = static_cast<int>(baud);
    }
    // The measured-value mode to log in (lms_output_mode.hpp): a mean of n scans, a sub-range
    // of values [first, last] counted from 1, or partial scans merged into full ones.
    int mean = 0;
    int first = 0;
    int last = 0;
    if (node["mean"]) mean = static_cast<int>(y.Integer(node["mean"], "sensor.mean"));
    if (node["subrange"]) {
        const YAML::Node r = node["subrange"];
        y.ExpectSequence(r, "sensor.subrange");
        if (r.size() != 2) y.Fail(r, "sensor.subrange", "expected [FIRST, LAST]");
        first = static_cast<int>(y.Integer(r[0], "sensor.subrange"));
        last = static_cast<int>(y.Integer(r[1], "sensor.subrange"));
        if (last == 0) y.Fail(r, "sensor.subrange", "values are counted from 1");
    }
    link.measuring_mode = ReadMeasuringMode(y, node);
    const bool partial =
        node["partial_scans"] && y.Boolean(node["partial_scans"], "sensor.partial_scans");
    try {
        link.output = sensor::MakeOutput(mean, first, last, partial);
    } catch (const Error& e) {
        y.Fail(node, "sensor", e.what());
    }
    return link;
}

recording::SensorInfo ReadSensor(const YamlFields& y, const YAML::Node& node) {
    y.ExpectMap(node, "sensor",
                {"model", "fov_deg", "res_deg", "units", "max_range_m", "mount", "link", "baud",
                 "device", "host", "port", "mean", "subrange", "partial_scans", "measuring_mode"});
    recording::SensorInfo sensor;
    if (node["model"]) sensor.model = y.Choice(node["model"], "sensor.model", {"LMS200"});
    sensor.fov_deg = y.NumberOr(node, "sensor", "fov_deg", sensor.fov_deg);
    sensor.res_deg = y.NumberOr(node, "sensor", "res_deg", sensor.res_deg);
    // The LMS200's variants (reference: 100 deg at 0.25/0.5/1 deg, 180 deg at 0.5/1 deg).
    const bool known =
        (sensor.fov_deg == 180.0 && (sensor.res_deg == 0.5 || sensor.res_deg == 1.0)) ||
        (sensor.fov_deg == 100.0 &&
         (sensor.res_deg == 0.25 || sensor.res_deg == 0.5 || sensor.res_deg == 1.0));
    if (!known) {
        y.Fail(node, "sensor.fov_deg/res_deg",
               "expected an LMS200 variant: 180 at 0.5 or 1, or 100 at 0.25, 0.5 or 1");
    }
    if (node["units"]) {
        sensor.units = y.Choice(node["units"], "sensor.units", {"mm", "cm"}) == "mm"
                           ? recording::RangeUnit::kMillimetre
                           : recording::RangeUnit::kCentimetre;
    }
    if (node["max_range_m"])
        sensor.max_range_m = y.PositiveNumber(node["max_range_m"], "sensor.max_range_m");
    // What the unit can send as a range in its units (lms_measuring_mode.hpp, MaxRange): in cm
    // the 8 m / 80 m modes' 81.82 m (the LMS200 reaches 80 m); in mm 8.182 m in the 8 m modes,
    // 16.374 m in the 16 m and 32.758 m in the 32 m modes. A longer return is "above maximum"
    // on the wire (recorded 0), so a max_range_m beyond the logged mode's reach is refused
    // rather than silently cut (docs/lms200.md, measuring modes).
    const bool mm = sensor.units == recording::RangeUnit::kMillimetre;
    const std::uint8_t mode = ReadMeasuringMode(y, node).value_or(std::uint8_t{0x00});
    const double reach_m = !mm ? 81.82 : mode == 0x00 ? 8.182 : mode == 0x04 ? 16.374 : 32.758;
    if (sensor.max_range_m > reach_m) {
        std::string expected;
        if (!mm) {
            expected = "at most 81.82 (cm: the LMS200's 80 m range)";
        } else if (sensor.max_range_m <= 32.758) {
            expected = std::string(mode == 0x00 ? "at most 8.182 in measuring_mode 8m (the "
                                                  "unit's start mode; mm)"
                                                : "at most 16.374 in measuring_mode 16m (mm)") +
                       "; beyond 8.182 m set measuring_mode: 16m (to 16.374) or 32m (to "
                       "32.758), or units: cm (to 81.82)";
        } else {
            expected =
                "at most 32.758 (mm: the 32 m measuring modes' 15 range bits; units: cm "
                "for up to 81.82)";
        }
        y.Fail(node["max_range_m"], "sensor.max_range_m",
               "expected " + expected + ", got " + std::to_string(sensor.max_range_m));
    }
    if (node["mount"]) sensor.mount = y.PoseOf(node["mount"], "sensor.mount");
    return sensor;
}

ObscurantConfig ReadObscurant(const YamlFields& y, const YAML::Node& node) {
    y.ExpectMap(
        node, "obscurant",
        {"type", "visibility_m", "region", "position", "ignite_s", "candle_fraction", "downwash"});
    ObscurantConfig o;
    const std::string type = y.Choice(y.Required(node, "obscurant", "type"), "obscurant.type",
                                      {"none", "uniform", "candle"});
    o.type = type == "none"      ? ObscurantType::kNone
             : type == "uniform" ? ObscurantType::kUniform
                                 : ObscurantType::kCandle;
    const auto only_for = [&](const char* key, ObscurantType wanted, const char* name) {
        if (node[key] && o.type != wanted) {
            y.Fail(y.KeyOf(node, key), std::string("obscurant.") + key,
                   std::string("only for type ") + name);
        }
    };
    only_for("visibility_m", ObscurantType::kUniform, "uniform");
    only_for("region", ObscurantType::kUniform, "uniform");
    only_for("position", ObscurantType::kCandle, "candle");
    only_for("ignite_s", ObscurantType::kCandle, "candle");
    only_for("candle_fraction", ObscurantType::kCandle, "candle");
    if (o.type == ObscurantType::kUniform) {
        o.visibility_m = y.PositiveNumber(y.Required(node, "obscurant", "visibility_m"),
                                          "obscurant.visibility_m");
        if (node["region"]) {
            const YAML::Node r = node["region"];
            y.ExpectMap(r, "obscurant.region", {"min", "max"});
            const Eigen::Vector3d min =
                y.Vector3(y.Required(r, "obscurant.region", "min"), "obscurant.region.min");
            const Eigen::Vector3d max =
                y.Vector3(y.Required(r, "obscurant.region", "max"), "obscurant.region.max");
            if (!(min.array() < max.array()).all())
                y.Fail(r, "obscurant.region", "expected min < max on every axis");
            o.region = std::make_pair(min, max);
        }
    }
    if (o.type == ObscurantType::kCandle) {
        o.candle_position =
            y.Vector3(y.Required(node, "obscurant", "position"), "obscurant.position");
        o.ignite_s = y.NumberOr(node, "obscurant", "ignite_s", 0.0);
        o.candle_fraction = y.NumberOr(node, "obscurant", "candle_fraction", o.candle_fraction);
        if (!(o.candle_fraction > 0.0 && o.candle_fraction <= 1.0)) {
            y.Fail(node["candle_fraction"], "obscurant.candle_fraction", "expected (0, 1]");
        }
    }
    if (node["downwash"]) {
        if (o.type == ObscurantType::kNone)
            y.Fail(y.KeyOf(node, "downwash"), "obscurant.downwash", "needs an obscurant to clear");
        const YAML::Node d = node["downwash"];
        y.ExpectMap(d, "obscurant.downwash", {"half_angle_deg", "clearing"});
        DownwashConfig downwash;
        downwash.half_angle_deg =
            y.NumberOr(d, "obscurant.downwash", "half_angle_deg", downwash.half_angle_deg);
        downwash.clearing = y.NumberOr(d, "obscurant.downwash", "clearing", downwash.clearing);
        if (!(downwash.half_angle_deg > 0.0 && downwash.half_angle_deg < 90.0)) {
            y.Fail(d["half_angle_deg"], "obscurant.downwash.half_angle_deg", "expected (0, 90)");
        }
        if (!(downwash.clearing >= 0.0 && downwash.clearing <= 1.0)) {
            y.Fail(d["clearing"], "obscurant.downwash.clearing", "expected [0, 1]");
        }
        o.downwash = downwash;
    }
    return o;
}

}  // namespace sistr::experiments
