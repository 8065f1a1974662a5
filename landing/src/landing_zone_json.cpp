// landing_zone.json (sistr-landing-zone/1) written from and read into LandingZoneResult, the
// one way sistr writes and reads its result files (recording/json_fields.hpp).
#include <nlohmann/json.hpp>

#include "sistr/core/error.hpp"
#include "sistr/landing/landing_zone_result.hpp"
#include "sistr/recording/json_fields.hpp"

namespace sistr::landing {
namespace {

using Json = nlohmann::json;
using recording::JsonFields;

Json SideJson(const LandingPass::SideObstacles& side) {
    return {
        {"returns", side.returns}, {"nearest_m", side.nearest_m}, {"tallest_m", side.tallest_m}};
}

Json PassFlatnessJson(const FlatnessSummary& f) {
    const HoverScanSummary& h = f.hover;
    return {{"scans", f.scans},
            {"flat_scans", f.flat_scans},
            {"hover",
             {{"t", h.t},
              {"flat", h.flat},
              {"why", h.why},
              {"slope_deg", h.slope_deg},
              {"max_residual_m", h.max_residual_m},
              {"returns_beneath", h.returns_beneath},
              {"sensor_x", h.sensor_x},
              {"sensor_y", h.sensor_y},
              {"above_ground_left", SideJson(h.above_ground_left)},
              {"above_ground_right", SideJson(h.above_ground_right)}}}};
}

Json ResultJson(const LandingZoneResult& r) {
    const LandingSite& s = r.site;
    const LandingPlatform& p = r.platform;
    const LandingGridSummary& g = r.grid;
    Json j{{"format", kLandingZoneFormat}, {"found", s.found}};
    if (s.found) {
        j.update({{"x", s.x_m},
                  {"y", s.y_m},
                  {"z", s.z_m},
                  {"cost", s.cost},
                  {"slope_deg", s.slope_deg},
                  {"roughness_m", s.roughness_m},
                  {"rms_roughness_m", s.rms_roughness_m},
                  {"margin_m", s.margin_m},
                  {"margin_to", s.margin_to},
                  {"clearance_m", s.clearance_m}});
    } else {
        j["reason"] = s.reason;
    }
    j["platform"] = {{"name", p.name},
                     {"rotor_diameter_m", p.rotor_diameter_m},
                     {"max_slope_deg", p.max_slope_deg},
                     {"max_roughness_m", p.max_roughness_m},
                     {"slope_weight", p.slope_weight},
                     {"roughness_weight", p.roughness_weight},
                     {"clearance_weight", p.clearance_weight}};
    j["grid"] = {{"cell_height", g.cell_height == CellHeight::kMedian ? "median" : "mean"},
                 {"rows", g.rows},
                 {"cols", g.cols},
                 {"cell_m", g.cell_m},
                 {"cell_rule", g.cell_rule},
                 {"x_mid_m", g.x_mid_m},
                 {"y_mid_m", g.y_mid_m},
                 {"measured_cells", g.measured_cells},
                 {"known_cells", g.known_cells},
                 {"window_cells", g.window_cells},
                 {"stride_cells", g.stride_cells}};
    j["points"] = r.points;
    j["files"] = r.files;
    j["source"] = r.source;
    if (r.pass) {
        j["t_from_s"] = r.pass->t_from_s;
        j["t_to_s"] = r.pass->t_to_s;
        j["flatness"] = PassFlatnessJson(r.pass->flatness);
    }
    return j;
}

LandingPass::SideObstacles ReadSide(const JsonFields& f, const std::string& at) {
    return {f.Get<int>(at + "/returns"), f.Get<double>(at + "/nearest_m"),
            f.Get<double>(at + "/tallest_m")};
}

PassSummary ReadPass(const JsonFields& f) {
    PassSummary p;
    p.t_from_s = f.Get<double>("/t_from_s");
    p.t_to_s = f.Get<double>("/t_to_s");
    p.flatness.scans = f.Get<std::size_t>("/flatness/scans");
    p.flatness.flat_scans = f.Get<std::size_t>("/flatness/flat_scans");
    HoverScanSummary& h = p.flatness.hover;
    const std::string at = "/flatness/hover/";
    h.t = f.Get<double>(at + "t");
    h.flat = f.Get<bool>(at + "flat");
    h.why = f.Get<std::string>(at + "why");
    h.slope_deg = f.Get<double>(at + "slope_deg");
    h.max_residual_m = f.Get<double>(at + "max_residual_m");
    h.returns_beneath = f.Get<int>(at + "returns_beneath");
    h.sensor_x = f.Get<double>(at + "sensor_x");
    h.sensor_y = f.Get<double>(at + "sensor_y");
    h.above_ground_left = ReadSide(f, at + "above_ground_left");
    h.above_ground_right = ReadSide(f, at + "above_ground_right");
    return p;
}

}  // namespace

void WriteLandingZoneJson(const LandingZoneResult& result, const std::filesystem::path& file) {
    recording::WriteJsonFile(file, ResultJson(result));
}

LandingZoneResult ReadLandingZoneJson(const std::filesystem::path& file) {
    const Json root = recording::ReadJsonFile(file);
    const JsonFields f(root, file.string());
    const std::string format = f.Get<std::string>("/format");
    if (format != kLandingZoneFormat) {
        throw Error(file.string() + ": /format is \"" + format + "\", expected \"" +
                    kLandingZoneFormat + "\"");
    }
    LandingZoneResult r;
    LandingSite& s = r.site;
    s.found = f.Get<bool>("/found");
    if (s.found) {
        s.x_m = f.Get<double>("/x");
        s.y_m = f.Get<double>("/y");
        s.z_m = f.Get<double>("/z");
        s.cost = f.Get<double>("/cost");
        s.slope_deg = f.Get<double>("/slope_deg");
        s.roughness_m = f.Get<double>("/roughness_m");
        s.rms_roughness_m = f.Get<double>("/rms_roughness_m");
        s.margin_m = f.Get<double>("/margin_m");
        s.margin_to = f.Get<std::string>("/margin_to");
        s.clearance_m = f.Get<double>("/clearance_m");
    } else {
        s.reason = f.Get<std::string>("/reason");
    }
    LandingPlatform& p = r.platform;
    p.name = f.Get<std::string>("/platform/name");
    p.rotor_diameter_m = f.Get<double>("/platform/rotor_diameter_m");
    p.max_slope_deg = f.Get<double>("/platform/max_slope_deg");
    p.max_roughness_m = f.Get<double>("/platform/max_roughness_m");
    p.slope_weight = f.Get<double>("/platform/slope_weight");
    p.roughness_weight = f.Get<double>("/platform/roughness_weight");
    p.clearance_weight = f.Get<double>("/platform/clearance_weight");
    LandingGridSummary& g = r.grid;
    const std::string height = f.Get<std::string>("/grid/cell_height");
    if (height != "mean" && height != "median") {
        throw Error(file.string() + ": /grid/cell_height is \"" + height +
                    "\", expected \"mean\" or \"median\"");
    }
    g.cell_height = height == "median" ? CellHeight::kMedian : CellHeight::kMean;
    g.rows = f.Get<int>("/grid/rows");
    g.cols = f.Get<int>("/grid/cols");
    g.cell_m = f.Get<double>("/grid/cell_m");
    g.cell_rule = f.Get<std::string>("/grid/cell_rule");
    g.x_mid_m = f.Get<double>("/grid/x_mid_m");
    g.y_mid_m = f.Get<double>("/grid/y_mid_m");
    g.measured_cells = f.Get<long long>("/grid/measured_cells");
    g.known_cells = f.Get<long long>("/grid/known_cells");
    g.window_cells = f.Get<int>("/grid/window_cells");
    g.stride_cells = f.Get<int>("/grid/stride_cells");
    r.points = f.Get<std::size_t>("/points");
    r.files = f.Get<std::vector<std::string>>("/files");
    r.source = f.Get<std::string>("/source");
    if (f.Has("/flatness")) r.pass = ReadPass(f);
    return r;
}

}  // namespace sistr::landing
