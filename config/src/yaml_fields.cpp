#include "sistr/config/yaml_fields.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sistr/core/error.hpp"

namespace sistr::config {
namespace {

std::string Shown(const YAML::Node& node) {
    if (!node.IsDefined() || node.IsNull()) return "nothing";
    if (node.IsScalar()) return "'" + node.Scalar() + "'";
    if (node.IsSequence()) return "a list";
    return "a map";
}

std::string Join(std::initializer_list<std::string_view> words) {
    std::string out;
    for (std::string_view w : words) {
        if (!out.empty()) out += ", ";
        out += w;
    }
    return out;
}

}  // namespace

YAML::Node YamlFields::Load() const {
    try {
        return YAML::LoadFile(file_.string());
    } catch (const YAML::BadFile&) {
        throw Error(file_.string() + ": cannot open");
    } catch (const YAML::ParserException& e) {
        throw Error(file_.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
    }
}

YAML::Node YamlFields::LoadText(const std::string& text) const {
    try {
        return YAML::Load(text);
    } catch (const YAML::ParserException& e) {
        throw Error(file_.string() + ":" + std::to_string(e.mark.line + 1) + ":" +
                    std::to_string(e.mark.column + 1) + ": YAML syntax error: " + e.msg);
    }
}

void YamlFields::Fail(const YAML::Node& node, const std::string& key_path,
                      const std::string& what) const {
    std::string where = file_.string();
    if (node.IsDefined() && node.Mark().line >= 0) {
        where += ":" + std::to_string(node.Mark().line + 1);
    }
    throw Error(where + ": " + key_path + ": " + what);
}

void YamlFields::ExpectMap(const YAML::Node& node, const std::string& key_path,
                           std::initializer_list<std::string_view> allowed) const {
    if (!node.IsMap())
        Fail(node, key_path, "expected a map with keys " + Join(allowed) + ", got " + Shown(node));
    for (const auto& entry : node) {
        // A key may itself be a list or a map in YAML ("? [a, b]: c"); ours are plain names.
        if (!entry.first.IsScalar()) {
            Fail(entry.first, key_path, "expected a plain key name, got " + Shown(entry.first));
        }
        const std::string key = entry.first.as<std::string>();
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
            Fail(entry.first, key_path.empty() ? key : key_path + "." + key,
                 "unknown key (expected one of " + Join(allowed) + ")");
        }
    }
}

void YamlFields::ExpectSequence(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsSequence()) Fail(node, key_path, "expected a list, got " + Shown(node));
}

YAML::Node YamlFields::Required(const YAML::Node& map, const std::string& key_path,
                                const std::string& key) const {
    const YAML::Node child = map[key];
    if (!child.IsDefined() || child.IsNull()) {
        Fail(map, key_path.empty() ? key : key_path + "." + key, "missing (required)");
    }
    return child;
}

YAML::Node YamlFields::KeyOf(const YAML::Node& map, const std::string& key) const {
    for (const auto& entry : map) {
        if (entry.first.as<std::string>() == key) return entry.first;
    }
    return map;
}

double YamlFields::Number(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsScalar()) Fail(node, key_path, "expected a number, got " + Shown(node));
    double value = 0.0;
    if (!YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
        Fail(node, key_path, "expected a finite number, got " + Shown(node));
    }
    return value;
}

double YamlFields::NumberOr(const YAML::Node& map, const std::string& key_path,
                            const std::string& key, double fallback) const {
    const YAML::Node child = map[key];
    if (!child.IsDefined()) return fallback;
    return Number(child, key_path.empty() ? key : key_path + "." + key);
}

double YamlFields::PositiveNumber(const YAML::Node& node, const std::string& key_path) const {
    const double value = Number(node, key_path);
    if (!(value > 0.0)) Fail(node, key_path, "expected a number > 0, got " + Shown(node));
    return value;
}

long long YamlFields::Integer(const YAML::Node& node, const std::string& key_path) const {
    long long value = 0;
    if (!node.IsScalar() || !YAML::convert<long long>::decode(node, value)) {
        Fail(node, key_path, "expected a whole number, got " + Shown(node));
    }
    return value;
}

bool YamlFields::Boolean(const YAML::Node& node, const std::string& key_path) const {
    bool value = false;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
        Fail(node, key_path, "expected true or false, got " + Shown(node));
    }
    return value;
}

std::string YamlFields::String(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsScalar()) Fail(node, key_path, "expected text, got " + Shown(node));
    return node.Scalar();
}

std::string YamlFields::Choice(const YAML::Node& node, const std::string& key_path,
                               std::initializer_list<std::string_view> choices) const {
    const std::string value = String(node, key_path);
    if (std::find(choices.begin(), choices.end(), value) == choices.end()) {
        Fail(node, key_path, "expected one of " + Join(choices) + ", got '" + value + "'");
    }
    return value;
}

Eigen::Vector3d YamlFields::Vector3(const YAML::Node& node, const std::string& key_path) const {
    if (!node.IsSequence() || node.size() != 3) {
        Fail(node, key_path, "expected a list of 3 numbers [a, b, c], got " + Shown(node));
    }
    return {Number(node[0], key_path + "[0]"), Number(node[1], key_path + "[1]"),
            Number(node[2], key_path + "[2]")};
}

Pose YamlFields::PoseOf(const YAML::Node& node, const std::string& key_path,
                        std::initializer_list<std::string_view> extra_keys) const {
    std::vector<std::string_view> allowed = {"xyz", "rpy", "rpy_deg"};
    allowed.insert(allowed.end(), extra_keys.begin(), extra_keys.end());
    if (!node.IsMap()) Fail(node, key_path, "expected {xyz: [x, y, z], rpy_deg: [r, p, y]}");
    for (const auto& entry : node) {
        // A key may itself be a list or a map in YAML ("? [a, b]: c"); ours are plain names.
        if (!entry.first.IsScalar()) {
            Fail(entry.first, key_path, "expected a plain key name, got " + Shown(entry.first));
        }
        const std::string key = entry.first.as<std::string>();
        if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
            Fail(entry.first, key_path + "." + key,
                 "unknown key (expected xyz, rpy or rpy_deg" +
                     std::string(extra_keys.size() ? ", " + Join(extra_keys) : "") + ")");
        }
    }
    const Eigen::Vector3d xyz = Vector3(Required(node, key_path, "xyz"), key_path + ".xyz");
    Eigen::Vector3d rpy = Eigen::Vector3d::Zero();
    if (node["rpy"] && node["rpy_deg"]) {
        Fail(node, key_path, "give the rotation once, as rpy (rad) or rpy_deg (deg), not both");
    }
    if (node["rpy"]) rpy = Vector3(node["rpy"], key_path + ".rpy");
    if (node["rpy_deg"]) rpy = Vector3(node["rpy_deg"], key_path + ".rpy_deg") * (M_PI / 180.0);
    return Pose::FromXyzRpy(xyz.x(), xyz.y(), xyz.z(), rpy.x(), rpy.y(), rpy.z());
}

}  // namespace sistr::config
