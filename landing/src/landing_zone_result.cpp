#include "sistr/landing/landing_zone_result.hpp"

#include <algorithm>
#include <cmath>

#include "sistr/recording/csv_writer.hpp"

namespace sistr::landing {

std::vector<std::string> LandingPanelFileNames() {
    return {"lz_a_input_3d.png",   "lz_b_overhead_elevation.png", "lz_c_output_site.png",
            "lz_d_slope_cost.png", "lz_e_roughness_cost.png",     "lz_f_total_cost.png"};
}

LandingZoneResult MakeLandingZoneResult(const LandingZone& zone, std::size_t points,
                                        const std::string& cell_rule, const std::string& source) {
    LandingZoneResult r;
    r.site = zone.site;
    r.platform = zone.config.platform;
    LandingGridSummary& g = r.grid;
    g.cell_height = zone.config.cell_height;
    g.rows = zone.grid.rows;
    g.cols = zone.grid.cols;
    g.cell_m = zone.grid.cell_m;
    g.cell_rule = cell_rule;
    g.x_mid_m = zone.grid.x_mid_m;
    g.y_mid_m = zone.grid.y_mid_m;
    g.measured_cells = std::count(zone.grid.measured.begin(), zone.grid.measured.end(), 1);
    g.known_cells = std::count_if(zone.grid.z_m.begin(), zone.grid.z_m.end(),
                                  [](double z) { return !std::isnan(z); });
    g.window_cells = 2 * zone.half_window_cells + 1;
    g.stride_cells = zone.planes.stride_cells;
    r.points = points;
    r.files = LandingPanelFileNames();
    r.source = source;
    return r;
}

LandingZoneResult MakeLandingZoneResult(const LandingPass& pass, const std::string& cell_rule,
                                        const std::string& source) {
    LandingZoneResult r = MakeLandingZoneResult(pass.zone, pass.cloud.Points(), cell_rule, source);
    PassSummary p;
    p.t_from_s = pass.t_from_s;
    p.t_to_s = pass.t_to_s;
    p.flatness.scans = pass.flatness.size();
    p.flatness.flat_scans = pass.FlatScans();
    const ScanFlatness& hover = pass.flatness[pass.hover_scan];
    HoverScanSummary& h = p.flatness.hover;
    h.t = hover.t;
    h.flat = hover.flat;
    h.why = hover.why;
    h.slope_deg = hover.slope_deg;
    h.max_residual_m = hover.max_residual_m;
    h.returns_beneath = hover.points_beneath;
    h.sensor_x = pass.cloud.scans[pass.hover_scan].sensor_w.x();
    h.sensor_y = pass.cloud.scans[pass.hover_scan].sensor_w.y();
    h.above_ground_left = pass.hover_left;
    h.above_ground_right = pass.hover_right;
    r.pass = p;
    return r;
}

void WriteScanFlatnessCsv(const LandingPass& pass, const std::filesystem::path& file) {
    recording::CsvWriter csv(
        file, "t,sensor_x,sensor_y,sensor_z,flat,returns_beneath,slope_deg,max_residual_m");
    for (std::size_t i = 0; i < pass.flatness.size(); ++i) {
        const ScanFlatness& f = pass.flatness[i];
        const Eigen::Vector3d& p = pass.cloud.scans[i].sensor_w;
        csv.Write(recording::CsvRow()
                      .Number(f.t)
                      .Number(p.x())
                      .Number(p.y())
                      .Number(p.z())
                      .Integer(f.flat ? 1 : 0)
                      .Integer(f.points_beneath)
                      .Number(f.slope_deg)
                      .Number(f.max_residual_m));
    }
    csv.Close();
}

}  // namespace sistr::landing
