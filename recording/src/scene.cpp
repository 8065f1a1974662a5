#include "sistr/recording/scene.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sistr/core/error.hpp"
#include "sistr/recording/csv_fields.hpp"

namespace sistr::recording {
namespace {

using Json = nlohmann::ordered_json;

class SceneParser {
  public:
    explicit SceneParser(std::string origin) : origin_(std::move(origin)) {}

    [[noreturn]] void Fail(const std::string& field, const std::string& what) const {
        throw Error(origin_ + ": field '" + field + "': " + what);
    }

    double Number(const Json& object, const std::string& key, const std::string& where) const {
        const auto it = object.find(key);
        if (it == object.end()) Fail(where + key, "missing (expected a number)");
        if (!it->is_number()) Fail(where + key, "expected a number, got " + it->dump());
        const double v = it->get<double>();
        if (!std::isfinite(v)) Fail(where + key, "expected a finite number");
        return v;
    }

    double Positive(const Json& object, const std::string& key, const std::string& where) const {
        const double v = Number(object, key, where);
        if (!(v > 0.0)) Fail(where + key, "expected > 0, got " + object.at(key).dump());
        return v;
    }

    Eigen::Vector3d Point(const Json& object, const std::string& key,
                          const std::string& where) const {
        const auto it = object.find(key);
        if (it == object.end()) Fail(where + key, "missing (expected [x, y, z])");
        if (!it->is_array() || it->size() != 3) {
            Fail(where + key, "expected [x, y, z], got " + it->dump());
        }
        Eigen::Vector3d p;
        for (int i = 0; i < 3; ++i) {
            const Json& v = (*it)[static_cast<std::size_t>(i)];
            if (!v.is_number() || !std::isfinite(v.get<double>())) {
                Fail(where + key + "[" + std::to_string(i) + "]",
                     "expected a finite number, got " + v.dump());
            }
            p[i] = v.get<double>();
        }
        return p;
    }

    void OrderedBounds(const Eigen::Vector3d& min, const Eigen::Vector3d& max,
                       const std::string& where) const {
        for (int i = 0; i < 3; ++i) {
            if (!(min[i] < max[i])) {
                Fail(where + "max[" + std::to_string(i) + "]",
                     "expected greater than min[" + std::to_string(i) +
                         "] = " + FormatNumber(min[i]) + ", got " + FormatNumber(max[i]));
            }
        }
    }

    const Json& List(const Json& root, const std::string& key) const {
        static const Json kEmpty = Json::array();
        const auto it = root.find(key);
        if (it == root.end() || it->is_null()) return kEmpty;
        if (!it->is_array()) Fail(key, "expected a list, got " + it->dump());
        return *it;
    }

    std::string Material(const Json& object) const {
        const auto it = object.find("material");
        if (it == object.end()) return "";
        if (!it->is_string()) Fail("material", "expected text, got " + it->dump());
        return it->get<std::string>();
    }

  private:
    std::string origin_;
};

std::string Item(const std::string& list, std::size_t i) {
    return list + "[" + std::to_string(i) + "].";
}

}  // namespace

Scene ParseScene(const std::string& json_text, const std::string& origin) {
    const SceneParser p(origin);
    Json root;
    try {
        root = Json::parse(json_text);
    } catch (const Json::exception& e) {  // parse_error, or out_of_range for a number too large
        throw Error(origin + ": not valid JSON: " + e.what());
    }
    if (!root.is_object()) p.Fail("(top level)", "expected an object");
    const auto format = root.find("format");
    if (format == root.end() || *format != kSceneFormat) {
        p.Fail("format", "expected \"" + std::string(kSceneFormat) + "\", got " +
                             (format == root.end() ? std::string("nothing") : format->dump()));
    }
    Scene scene;
    if (root.contains("floor_z")) scene.floor_z = p.Number(root, "floor_z", "");
    const Json& boxes = p.List(root, "boxes");
    for (std::size_t i = 0; i < boxes.size(); ++i) {
        const std::string w = Item("boxes", i);
        SceneBox b{p.Point(boxes[i], "min", w), p.Point(boxes[i], "max", w), p.Material(boxes[i])};
        p.OrderedBounds(b.min, b.max, w);
        scene.boxes.push_back(b);
    }
    const Json& cylinders = p.List(root, "cylinders");
    for (std::size_t i = 0; i < cylinders.size(); ++i) {
        const std::string w = Item("cylinders", i);
        scene.cylinders.push_back(
            {p.Point(cylinders[i], "base", w), p.Positive(cylinders[i], "radius", w),
             p.Positive(cylinders[i], "height", w), p.Material(cylinders[i])});
    }
    const Json& wires = p.List(root, "wires");
    for (std::size_t i = 0; i < wires.size(); ++i) {
        const std::string w = Item("wires", i);
        SceneWire wire{p.Point(wires[i], "a", w), p.Point(wires[i], "b", w),
                       p.Positive(wires[i], "radius", w)};
        if ((wire.a - wire.b).norm() == 0.0) p.Fail(w + "b", "expected a point other than a");
        scene.wires.push_back(wire);
    }
    const Json& foliage = p.List(root, "foliage");
    for (std::size_t i = 0; i < foliage.size(); ++i) {
        const std::string w = Item("foliage", i);
        SceneFoliage f{p.Point(foliage[i], "min", w), p.Point(foliage[i], "max", w),
                       p.Positive(foliage[i], "hit_per_m", w)};
        p.OrderedBounds(f.min, f.max, w);
        scene.foliage.push_back(f);
    }
    Json unknown = Json::object();
    for (const auto& [key, value] : root.items()) {
        if (key != "format" && key != "floor_z" && key != "boxes" && key != "cylinders" &&
            key != "wires" && key != "foliage") {
            unknown[key] = value;
        }
    }
    scene.unknown_json = unknown.dump();
    return scene;
}

Scene ReadScene(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot open the scene");
    std::stringstream text;
    text << in.rdbuf();
    return ParseScene(text.str(), file.string());
}

std::string SceneToJson(const Scene& scene) {
    const auto point = [](const Eigen::Vector3d& p) { return Json::array({p.x(), p.y(), p.z()}); };
    Json root;
    root["format"] = kSceneFormat;
    root["floor_z"] = scene.floor_z;
    root["boxes"] = Json::array();
    for (const SceneBox& b : scene.boxes) {
        root["boxes"].push_back(
            {{"min", point(b.min)}, {"max", point(b.max)}, {"material", b.material}});
    }
    root["cylinders"] = Json::array();
    for (const SceneCylinder& c : scene.cylinders) {
        root["cylinders"].push_back({{"base", point(c.base)},
                                     {"radius", c.radius},
                                     {"height", c.height},
                                     {"material", c.material}});
    }
    root["wires"] = Json::array();
    for (const SceneWire& w : scene.wires) {
        root["wires"].push_back({{"a", point(w.a)}, {"b", point(w.b)}, {"radius", w.radius}});
    }
    root["foliage"] = Json::array();
    for (const SceneFoliage& f : scene.foliage) {
        root["foliage"].push_back(
            {{"min", point(f.min)}, {"max", point(f.max)}, {"hit_per_m", f.hit_per_m}});
    }
    const Json unknown = Json::parse(scene.unknown_json);
    for (const auto& [key, value] : unknown.items()) root[key] = value;
    return root.dump(2) + "\n";
}

void WriteScene(const std::filesystem::path& file, const Scene& scene) {
    std::ofstream out(file);
    out << SceneToJson(scene);
    if (!out.flush()) throw Error(file.string() + ": cannot write the scene");
}

}  // namespace sistr::recording
