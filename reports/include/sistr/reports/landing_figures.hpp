#pragma once
// The six panels of the seed paper's Fig. 3 (safe landing zone identification) and the per-scan
// flatness view of its Fig. 8, as PNG images. Inputs are plain rasters and points in the world
// frame W (m), so any landing-zone result can be drawn.
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace sistr::reports {

// A row-major raster: cell (r, c) is centred at (x_mid_m + (c + 0.5 - cols / 2) cell_m,
// y_mid_m + (r + 0.5 - rows / 2) cell_m); NaN cells are unknown and drawn grey.
struct LandingRaster {
    int rows = 0, cols = 0;
    double cell_m = 0.0, x_mid_m = 0.0, y_mid_m = 0.0;
    std::vector<double> values;
};

struct LandingSiteMark {
    double x_m = 0.0, y_m = 0.0;  // centre, W
    double rotor_diameter_m = 0.0;
};

struct LandingPanels {
    std::string title;                      // e.g. the recording's name
    std::vector<Eigen::Vector3d> points_w;  // the input map (subsampled for drawing)
    LandingRaster elevation_m;              // b: the raw elevation map
    LandingRaster slope_cost;               // d
    LandingRaster roughness_cost;           // e
    LandingRaster total_cost;               // f
    std::optional<LandingSiteMark> site;    // c marks it; absent: "no site"
    double cost_limit = 1.0;                // cost where a cell reaches a platform limit
};

// File names of the six panels, in the paper's order a-f.
struct LandingPanelFiles {
    std::string input_3d = "lz_a_input_3d.png";
    std::string overhead = "lz_b_overhead_elevation.png";
    std::string output = "lz_c_output_site.png";
    std::string slope_cost = "lz_d_slope_cost.png";
    std::string roughness_cost = "lz_e_roughness_cost.png";
    std::string total_cost = "lz_f_total_cost.png";
    std::vector<std::string> All() const {
        return {input_3d, overhead, output, slope_cost, roughness_cost, total_cost};
    }
};

// Writes the six PNGs into out_dir (which must exist). Throws sistr::Error on an empty raster.
LandingPanelFiles WriteLandingPanels(const LandingPanels& panels,
                                     const std::filesystem::path& out_dir);

// One raster overhead, metres equal on both axes, coloured over colour_range (values outside it
// clamped, unknown cells grey) with its colour bar labelled `label`: two rasters drawn over one
// range compare cell by cell (`sistr map`'s elevation before and after alignment).
// Line segments drawn over a raster figure, (x0, y0, x1, y1) in its metres: a map's links
// between scans that see the same surfaces, kept (white) and rejected (red).
struct RasterSegments {
    std::vector<std::array<double, 4>> kept, rejected;
};

void WriteRasterFigure(const LandingRaster& raster, const std::string& title,
                       const std::string& label, const std::filesystem::path& png,
                       const std::pair<double, double>& colour_range,
                       const RasterSegments& segments = {});
// The range the panels colour a raster over: its least known value to its 98th percentile, at
// least 0.01 wide.
std::pair<double, double> RasterColourRange(const LandingRaster& raster);

// One scan across the track (Fig. 8): returns as (s, z), green where they lie on the ground
// line, red where above it (an obstacle, or smoke); the span judged beneath the aircraft
// shaded, and the verdict in the title.
struct ScanProfile {
    std::string title;
    std::vector<double> s_m, z_m;
    std::vector<unsigned char> above_ground;
    double half_width_m = 1.0;
    double sensor_z_m = 0.0;
    double line_a = 0.0, line_b = 0.0;
    bool flat = false;
};
void WriteScanProfileFigure(const ScanProfile& profile, const std::filesystem::path& png);

// The flatness verdict of every scan of a pass against the carriage's along-track position:
// one bar per scan, green flat, red not.
struct FlatnessStrip {
    std::string title;
    std::vector<double> along_m;
    std::vector<unsigned char> flat;
};
void WriteFlatnessStripFigure(const FlatnessStrip& strip, const std::filesystem::path& png);

}  // namespace sistr::reports
