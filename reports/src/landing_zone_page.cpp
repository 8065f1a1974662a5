#include "sistr/reports/landing_zone_page.hpp"

#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/reports/landing_figures.hpp"
#include "sistr/reports/section_page.hpp"

namespace sistr::reports {
namespace {

namespace fs = std::filesystem;
using landing::LandingPass;
using landing::LandingZoneEntry;

template <typename Values>
LandingRaster Raster(const landing::ElevationGrid& grid, const Values& values) {
    return {grid.rows,    grid.cols,    grid.cell_m,
            grid.x_mid_m, grid.y_mid_m, std::vector<double>(values.begin(), values.end())};
}

// The six panels and the section of the page for one map or pass.
PageSection ZoneSection(const LandingZoneEntry& entry, const fs::path& page_dir) {
    const landing::LandingZone& zone = entry.Zone();
    const landing::LandingZoneResult& r = entry.result;
    LandingPanels panels;
    panels.title = entry.title;
    panels.points_w = entry.points_w;
    panels.elevation_m = Raster(zone.grid, zone.grid.z_m);
    panels.slope_cost = Raster(zone.grid, zone.costs.slope);
    panels.roughness_cost = Raster(zone.grid, zone.costs.roughness);
    panels.total_cost = Raster(zone.grid, zone.costs.total);
    const landing::LandingSite& s = r.site;
    if (s.found) panels.site = LandingSiteMark{s.x_m, s.y_m, r.platform.rotor_diameter_m};
    const std::vector<std::string> files = WriteLandingPanels(panels, entry.dir).All();
    // landing_zone.json lists the panels by the names landing gives them: the two must agree.
    if (files != r.files) {
        throw Error(entry.dir.string() +
                    ": the panels drawn are not the files landing_zone.json "
                    "lists (landing::LandingPanelFileNames)");
    }

    PageSection section;
    section.heading = entry.title;
    const landing::LandingGridSummary& g = r.grid;
    section.facts = {
        {"points", std::to_string(r.points)},
        {"grid", std::to_string(g.rows) + " x " + std::to_string(g.cols) + " cells of " +
                     Fixed(g.cell_m * 100, 2) + " cm (" + g.cell_rule + ")"},
        {"rotor window", std::to_string(g.window_cells) + " cells square, planes every " +
                             std::to_string(g.stride_cells) + " cell(s)"}};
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
    const fs::path rel = fs::relative(entry.dir, page_dir);
    const char* captions[] = {
        "a. input map 3-D", "b. input map overhead", "c. output map with the site",
        "d. slope cost",    "e. roughness cost",     "f. total cost"};
    for (std::size_t i = 0; i < files.size(); ++i)
        section.figures.push_back({(rel / files[i]).string(), captions[i]});
    return section;
}

// The hover scan and the flatness strip of a pass, first among the section's figures.
void AddFlatness(const LandingPass& pass, const fs::path& dir, const fs::path& page_dir,
                 double half_width_m, PageSection& section) {
    FlatnessStrip strip{pass.label + ": per-scan flatness", {}, {}};
    for (std::size_t i = 0; i < pass.flatness.size(); ++i) {
        strip.along_m.push_back(pass.cloud.scans[i].sensor_w.x());
        strip.flat.push_back(pass.flatness[i].flat ? 1 : 0);
    }
    WriteFlatnessStripFigure(strip, dir / "lz_flatness_strip.png");
    const auto& hover = pass.flatness[pass.hover_scan];
    ScanProfile profile{pass.label + ": scan at t = " + Fixed(hover.t, 2) + " s",
                        hover.s_m,
                        hover.z_m,
                        hover.above_ground,
                        half_width_m,
                        pass.cloud.scans[pass.hover_scan].sensor_w.z(),
                        hover.line_a,
                        hover.line_b,
                        hover.flat};
    WriteScanProfileFigure(profile, dir / "lz_hover_scan.png");
    const fs::path rel = fs::relative(dir, page_dir);
    section.facts.push_back({"flat scans", std::to_string(pass.FlatScans()) + " of " +
                                               std::to_string(pass.flatness.size())});
    section.facts.push_back(
        {"hover scan", hover.flat ? std::string("flat beneath") : "not flat: " + hover.why});
    section.facts.push_back({"obstacles on the left", SideObstaclesText(pass.hover_left)});
    section.facts.push_back({"obstacles on the right", SideObstaclesText(pass.hover_right)});
    section.figures.insert(section.figures.begin(),
                           {(rel / "lz_flatness_strip.png").string(), "flatness of every scan"});
    section.figures.insert(section.figures.begin(),
                           {(rel / "lz_hover_scan.png").string(), "the hover scan (Fig. 8)"});
}

}  // namespace

std::string SideObstaclesText(const LandingPass::SideObstacles& side) {
    if (side.returns == 0) return "none";
    return std::to_string(side.returns) + " returns from " + Fixed(side.nearest_m, 2) +
           " m out, up to " + Fixed(side.tallest_m, 2) + " m high";
}

void WriteLandingZonePage(const landing::LandingZoneRun& run, const fs::path& out_dir,
                          const std::string& input_name) {
    std::vector<PageSection> sections;
    for (const LandingZoneEntry& entry : run.entries) {
        sections.push_back(ZoneSection(entry, out_dir));
        if (entry.pass) {
            AddFlatness(*entry.pass, entry.dir, out_dir, run.flatness.half_width_m,
                        sections.back());
        }
    }
    WriteSectionPage(out_dir / "landing_zone.html", "Safe landing zone: " + input_name, sections,
                     "landing-zone report");
}

}  // namespace sistr::reports
