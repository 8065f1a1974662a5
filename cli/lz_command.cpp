// sistr lz MAP_OR_RECORDING --rotor-diameter 2.0 --out DIR: the seed paper's safe landing zone
// (section 2.2, Fig. 3): the six panels as PNG, DIR/landing_zone.json and landing_zone.html.
// A map is a PLY file or a directory holding map.ply; a recording (directory or store run) is
// projected into a point cloud first (its scene is never read) and also gets the per-scan
// flatness check of the field test (section 5, Fig. 8); --split-at-events / --split-at T makes
// one pass per stretch of the recording (clear air, then smoke), each in DIR/pass-N/.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "run_source.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/landing/landing_pass.hpp"
#include "sistr/recording/csv_writer.hpp"
#include "sistr/recording/ply_points.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/reports/landing_figures.hpp"
#include "sistr/reports/section_page.hpp"

namespace sistr::cli {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;
using landing::LandingPass;
using landing::LandingZone;

reports::LandingRaster Raster(const landing::ElevationGrid& grid,
                              const std::vector<double>& values) {
    return {grid.rows, grid.cols, grid.cell_m, grid.x_mid_m, grid.y_mid_m, values};
}

Json SiteJson(const LandingZone& zone, const std::string& cell_rule) {
    const landing::LandingSite& s = zone.site;
    const landing::LandingPlatform& p = zone.config.platform;
    Json j{{"format", "sistr-landing-zone/1"}, {"found", s.found}};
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
    const auto known = std::count_if(zone.grid.z_m.begin(), zone.grid.z_m.end(),
                                     [](double z) { return !std::isnan(z); });
    const auto measured = std::count(zone.grid.measured.begin(), zone.grid.measured.end(), 1);
    j["platform"] = {{"name", p.name},
                     {"rotor_diameter_m", p.rotor_diameter_m},
                     {"max_slope_deg", p.max_slope_deg},
                     {"max_roughness_m", p.max_roughness_m},
                     {"slope_weight", p.slope_weight},
                     {"roughness_weight", p.roughness_weight},
                     {"clearance_weight", p.clearance_weight}};
    j["grid"] = {{"cell_height",
                  zone.config.cell_height == landing::CellHeight::kMedian ? "median" : "mean"},
                 {"rows", zone.grid.rows},
                 {"cols", zone.grid.cols},
                 {"cell_m", zone.grid.cell_m},
                 {"cell_rule", cell_rule},
                 {"x_mid_m", zone.grid.x_mid_m},
                 {"y_mid_m", zone.grid.y_mid_m},
                 {"measured_cells", measured},
                 {"known_cells", known},
                 {"window_cells", 2 * zone.half_window_cells + 1},
                 {"stride_cells", zone.planes.stride_cells}};
    return j;
}

// The six panels, landing_zone.json and the section of the page for one map.
reports::PageSection WriteZone(const LandingZone& zone, const std::vector<Eigen::Vector3d>& points,
                               const std::string& title, const fs::path& dir,
                               const fs::path& page_dir, const std::string& cell_rule, Json extra) {
    fs::create_directories(dir);
    reports::LandingPanels panels;
    panels.title = title;
    panels.points_w = points;
    panels.elevation_m = Raster(zone.grid, zone.grid.z_m);
    panels.slope_cost = Raster(zone.grid, zone.costs.slope);
    panels.roughness_cost = Raster(zone.grid, zone.costs.roughness);
    panels.total_cost = Raster(zone.grid, zone.costs.total);
    if (zone.site.found)
        panels.site = reports::LandingSiteMark{zone.site.x_m, zone.site.y_m,
                                               zone.config.platform.rotor_diameter_m};
    const reports::LandingPanelFiles files = reports::WriteLandingPanels(panels, dir);
    Json j = SiteJson(zone, cell_rule);
    j["points"] = points.size();
    j["files"] = files.All();
    if (!extra.is_null()) j.update(extra);
    std::ofstream(dir / "landing_zone.json") << j.dump(2) << '\n';

    reports::PageSection section;
    section.heading = title;
    const landing::LandingSite& s = zone.site;
    section.facts = {
        {"points", std::to_string(points.size())},
        {"grid", std::to_string(zone.grid.rows) + " x " + std::to_string(zone.grid.cols) +
                     " cells of " + Fixed(zone.grid.cell_m * 100, 2) + " cm (" + cell_rule + ")"},
        {"rotor window", std::to_string(2 * zone.half_window_cells + 1) +
                             " cells square, planes every " +
                             std::to_string(zone.planes.stride_cells) + " cell(s)"}};
    if (s.found) {
        section.facts.push_back({"site (x, y)", Fixed(s.x_m, 3) + ", " + Fixed(s.y_m, 3) + " m"});
        section.facts.push_back(
            {"slope, roughness", Fixed(s.slope_deg, 2) + " deg, " + Fixed(s.roughness_m * 100, 1) +
                                     " cm largest off the plane (" +
                                     Fixed(s.rms_roughness_m * 100, 2) + " cm RMS)"});
        section.facts.push_back(
            {"margin to the nearest hazard", Fixed(s.margin_m, 2) + " m (" + s.margin_to + ")"});
        section.facts.push_back({"cost", Fixed(s.cost, 3)});
    } else {
        section.facts.push_back({"site", s.reason});
    }
    const fs::path rel = fs::relative(dir, page_dir);
    const char* captions[] = {
        "a. input map 3-D", "b. input map overhead", "c. output map with the site",
        "d. slope cost",    "e. roughness cost",     "f. total cost"};
    const auto all = files.All();
    for (std::size_t i = 0; i < all.size(); ++i)
        section.figures.push_back({(rel / all[i]).string(), captions[i]});
    return section;
}

Json SideJson(const LandingPass::SideObstacles& side) {
    return {
        {"returns", side.returns}, {"nearest_m", side.nearest_m}, {"tallest_m", side.tallest_m}};
}

std::string SideText(const LandingPass::SideObstacles& side) {
    if (side.returns == 0) return "none";
    return std::to_string(side.returns) + " returns from " + Fixed(side.nearest_m, 2) +
           " m out, up to " + Fixed(side.tallest_m, 2) + " m high";
}

Json FlatnessJson(const LandingPass& pass) {
    const landing::ScanFlatness& hover = pass.flatness[pass.hover_scan];
    return {{"scans", pass.flatness.size()},
            {"flat_scans", pass.FlatScans()},
            {"hover",
             {{"t", hover.t},
              {"flat", hover.flat},
              {"why", hover.why},
              {"slope_deg", hover.slope_deg},
              {"max_residual_m", hover.max_residual_m},
              {"returns_beneath", hover.points_beneath},
              {"sensor_x", pass.cloud.scans[pass.hover_scan].sensor_w.x()},
              {"sensor_y", pass.cloud.scans[pass.hover_scan].sensor_w.y()},
              {"above_ground_left", SideJson(pass.hover_left)},
              {"above_ground_right", SideJson(pass.hover_right)}}}};
}

void WriteFlatness(const LandingPass& pass, const fs::path& dir, const fs::path& page_dir,
                   double half_width_m, reports::PageSection& section) {
    recording::CsvWriter csv(
        dir / "scan_flatness.csv",
        "t,sensor_x,sensor_y,sensor_z,flat,returns_beneath,slope_deg,max_residual_m");
    reports::FlatnessStrip strip{pass.label + ": per-scan flatness", {}, {}};
    for (std::size_t i = 0; i < pass.flatness.size(); ++i) {
        const auto& f = pass.flatness[i];
        const Eigen::Vector3d& p = pass.cloud.scans[i].sensor_w;
        csv.Write(recording::CsvRow()
                      .Number(f.t)
                      .Number(p.x())
                      .Number(p.y())
                      .Number(p.z())
                      .Integer(f.flat ? 1 : 0)
                      .Integer(static_cast<long long>(f.points_beneath))
                      .Number(f.slope_deg)
                      .Number(f.max_residual_m));
        strip.along_m.push_back(p.x());
        strip.flat.push_back(f.flat ? 1 : 0);
    }
    csv.Close();
    reports::WriteFlatnessStripFigure(strip, dir / "lz_flatness_strip.png");
    const auto& hover = pass.flatness[pass.hover_scan];
    reports::ScanProfile profile{pass.label + ": scan at t = " + Fixed(hover.t, 2) + " s",
                                 hover.s_m,
                                 hover.z_m,
                                 hover.above_ground,
                                 half_width_m,
                                 pass.cloud.scans[pass.hover_scan].sensor_w.z(),
                                 hover.line_a,
                                 hover.line_b,
                                 hover.flat};
    reports::WriteScanProfileFigure(profile, dir / "lz_hover_scan.png");
    const fs::path rel = fs::relative(dir, page_dir);
    section.facts.push_back({"flat scans", std::to_string(pass.FlatScans()) + " of " +
                                               std::to_string(pass.flatness.size())});
    section.facts.push_back(
        {"hover scan", hover.flat ? std::string("flat beneath") : "not flat: " + hover.why});
    section.facts.push_back({"obstacles on the left", SideText(pass.hover_left)});
    section.facts.push_back({"obstacles on the right", SideText(pass.hover_right)});
    section.figures.insert(section.figures.begin(),
                           {(rel / "lz_flatness_strip.png").string(), "flatness of every scan"});
    section.figures.insert(section.figures.begin(),
                           {(rel / "lz_hover_scan.png").string(), "the hover scan (Fig. 8)"});
}

}  // namespace

Command AddLzCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "lz", "Safe landing zone from a map or a recording (seed paper Fig. 3 and Fig. 8)");
    struct Arguments {
        std::string input, out, store;
        landing::LandingZoneConfig config;
        double cell_m = 0.0;
        std::vector<double> split_at;
        bool split_at_events = false;
    };
    auto args = std::make_shared<Arguments>();
    command
        ->add_option("MAP_OR_RECORDING", args->input,
                     "map.ply (or a directory holding it), a recording directory, or a run of the "
                     "native store")
        ->required();
    command->add_option("--out", args->out, "Directory to write")->required();
    command
        ->add_option("--rotor-diameter", args->config.platform.rotor_diameter_m,
                     "Rotor diameter (m; SR100: 2.0)")
        ->capture_default_str();
    command->add_option(
        "--cell-size", args->cell_m,
        "Grid cell (m); default: eq. (6) from a recording's scanner, rotor / 40 for a map");
    command
        ->add_option("--max-slope-deg", args->config.platform.max_slope_deg,
                     "Steepest landing plane (deg)")
        ->capture_default_str();
    command
        ->add_option("--max-roughness", args->config.platform.max_roughness_m,
                     "Largest height off the landing plane under the rotor disc (m)")
        ->capture_default_str();
    command
        ->add_option("--slope-weight", args->config.platform.slope_weight, "Cost weight of slope")
        ->capture_default_str();
    command
        ->add_option("--roughness-weight", args->config.platform.roughness_weight,
                     "Cost weight of roughness")
        ->capture_default_str();
    command
        ->add_option("--clearance-weight", args->config.platform.clearance_weight,
                     "Cost weight of being near a hazard (0: lowest cost alone)")
        ->capture_default_str();
    command
        ->add_option("--fill-radius", args->config.fill_radius_m,
                     "Interpolation reach from a measured cell (m)")
        ->capture_default_str();
    command
        ->add_option("--cell-height", args->config.cell_height,
                     "What a cell of several points holds: mean (default) or median (ignores stray "
                     "smoke returns)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, landing::CellHeight>{
            {"mean", landing::CellHeight::kMean}, {"median", landing::CellHeight::kMedian}}));
    command->add_flag("--paper-stride", args->config.paper_stride,
                      "Fit planes every 1/8 rotor diameter, not every cell");
    command->add_option("--split-at", args->split_at,
                        "A recording: start a new pass at this time (s); repeatable");
    command->add_flag("--split-at-events", args->split_at_events,
                      "A recording: start a new pass wherever its run.events change the air (sistr "
                      "run's obscurant steps)");
    command->add_option("--store", args->store,
                        "Store to find runs in (default: $SISTR_STORE, else runs.sqlite)");
    return {
        command, [args]() {
            landing::LandingZoneConfig config = args->config;
            if (!(config.platform.rotor_diameter_m > 0.0)) {
                throw Error("--rotor-diameter: must be > 0 m, got " +
                            std::to_string(config.platform.rotor_diameter_m));
            }
            if (args->cell_m != 0.0) config.cell_m = args->cell_m;
            const fs::path out = args->out;
            fs::create_directories(out);
            fs::path input = args->input;
            fs::path ply;
            if (fs::is_regular_file(input))
                ply = input;
            else if (fs::is_directory(input) && fs::exists(input / "map.ply"))
                ply = input / "map.ply";
            std::vector<reports::PageSection> sections;
            Json summary;
            if (!ply.empty()) {
                const std::vector<Eigen::Vector3d> points = recording::ReadPlyPoints(ply);
                std::string rule = "given";
                if (!config.cell_m)
                    config.cell_m = config.platform.rotor_diameter_m / 40.0, rule = "rotor / 40";
                const LandingZone zone = landing::FindLandingZone(points, config);
                sections.push_back(WriteZone(zone, points, ply.filename().string(), out, out, rule,
                                             {{"source", ply.string()}}));
                summary = zone.site.found ? Json{{"x", zone.site.x_m}, {"y", zone.site.y_m}}
                                          : Json{{"found", false}};
                std::cout << (zone.site.found
                                  ? "landing site at " + Fixed(zone.site.x_m, 3) + ", " +
                                        Fixed(zone.site.y_m, 3) + " m: slope " +
                                        Fixed(zone.site.slope_deg, 2) + " deg, roughness " +
                                        Fixed(zone.site.roughness_m * 100, 1) + " cm, margin " +
                                        Fixed(zone.site.margin_m, 2) + " m"
                                  : zone.site.reason)
                          << '\n';
            } else {
                const RunSource source(args->input, args->store);
                const landing::RecordingPointCloud cloud =
                    landing::ReadRecordingPointCloud(source.Dir());
                landing::ScanFlatnessConfig flatness;
                flatness.half_width_m = 0.5 * config.platform.rotor_diameter_m;
                flatness.max_slope_deg = config.platform.max_slope_deg;
                flatness.max_residual_m = config.platform.max_roughness_m;
                const std::string rule = config.cell_m ? "given" : "eq. (6)";
                // The run's own name (a store run is exported to a temporary directory).
                const std::string name = recording::ReadRecordingMetadata(source.Dir()).name;
                std::vector<double> splits = args->split_at;
                if (args->split_at_events) {
                    for (double t : landing::ObscurantEventTimes(source.Dir())) splits.push_back(t);
                }
                // The whole recording at the top of DIR, then each pass in DIR/pass-N/.
                std::vector<std::pair<LandingPass, fs::path>> runs;
                runs.emplace_back(landing::AnalyseLandingPass(cloud, config, flatness, name), out);
                if (!splits.empty()) {
                    const auto passes = landing::SplitAtTimes(cloud, splits);
                    for (std::size_t k = 0; k < passes.size(); ++k) {
                        const std::string label = name + " pass " + std::to_string(k + 1);
                        runs.emplace_back(
                            landing::AnalyseLandingPass(passes[k], config, flatness, label),
                            out / ("pass-" + std::to_string(k + 1)));
                    }
                }
                for (const auto& [pass, dir] : runs) {
                    Json extra{{"source", source.Dir().string()},
                               {"t_from_s", pass.t_from_s},
                               {"t_to_s", pass.t_to_s},
                               {"flatness", FlatnessJson(pass)}};
                    const std::string title = pass.label + " (t " + Fixed(pass.t_from_s, 1) + "-" +
                                              Fixed(pass.t_to_s, 1) + " s)";
                    sections.push_back(
                        WriteZone(pass.zone, pass.cloud.AllPoints(), title, dir, out, rule, extra));
                    WriteFlatness(pass, dir, out, flatness.half_width_m, sections.back());
                    const auto& s = pass.zone.site;
                    std::cout << title << ": " << pass.FlatScans() << " of " << pass.flatness.size()
                              << " scans flat; "
                              << (s.found
                                      ? "landing site at " + Fixed(s.x_m, 3) + ", " +
                                            Fixed(s.y_m, 3) + " m, slope " + Fixed(s.slope_deg, 2) +
                                            " deg, roughness " + Fixed(s.roughness_m * 100, 1) +
                                            " cm, margin " + Fixed(s.margin_m, 2) + " m"
                                      : s.reason)
                              << "; hover scan "
                              << (pass.flatness[pass.hover_scan].flat ? "flat" : "not flat")
                              << ", obstacles left: " << SideText(pass.hover_left)
                              << ", right: " << SideText(pass.hover_right) << '\n';
                }
            }
            reports::WriteSectionPage(out / "landing_zone.html",
                                      "Safe landing zone: " + input.filename().string(), sections,
                                      "landing-zone report");
            std::cout << "wrote " << (out / "landing_zone.json").string() << " and "
                      << (out / "landing_zone.html").string() << '\n';
            return kExitOk;
        }};
}

}  // namespace sistr::cli
