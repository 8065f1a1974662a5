#pragma once
// The result `sistr lz` writes for one map or one pass of a recording: landing_zone.json
// (format sistr-landing-zone/1, docs/landing-zones.md). It holds what a reader of the result
// needs (the site, the platform, the grid, the per-scan flatness of a recording's pass), not the
// rasters, which the figures show. Lengths in m, angles in degrees, positions in W.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sistr/landing/landing_pass.hpp"
#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

inline constexpr const char* kLandingZoneFormat = "sistr-landing-zone/1";

// The six panels of the seed paper's Fig. 3, in its order a-f, as the report draws them beside
// landing_zone.json (named here so that the result lists them without drawing them).
std::vector<std::string> LandingPanelFileNames();

// The grid the zone was found on (landing_grid.hpp) and how its cell size was chosen.
struct LandingGridSummary {
    CellHeight cell_height = CellHeight::kMean;
    int rows = 0, cols = 0;
    double cell_m = 0.0;
    std::string cell_rule;  // "given", "eq. (6)" (a recording's scanner), "rotor / 40" (a map)
    double x_mid_m = 0.0, y_mid_m = 0.0;
    long long measured_cells = 0;  // cells holding a point
    long long known_cells = 0;     // measured or filled (landing_grid.hpp's fill radius)
    int window_cells = 0;          // the rotor window's side, 2 h + 1
    int stride_cells = 0;          // planes fitted every this many cells
};

// The scan over the landing area (LandingPass::hover_scan) and what it showed.
struct HoverScanSummary {
    double t = 0.0;
    bool flat = false;
    std::string why;  // why not flat ("" when flat)
    double slope_deg = 0.0, max_residual_m = 0.0;
    int returns_beneath = 0;
    double sensor_x = 0.0, sensor_y = 0.0;  // the sensor's origin, W
    LandingPass::SideObstacles above_ground_left, above_ground_right;
};

struct FlatnessSummary {
    std::size_t scans = 0, flat_scans = 0;
    HoverScanSummary hover;
};

// One recording pass's extra: its time span and the field test's per-scan flatness (Fig. 8).
struct PassSummary {
    double t_from_s = 0.0, t_to_s = 0.0;
    FlatnessSummary flatness;
};

struct LandingZoneResult {
    LandingSite site;  // row and col are not part of the result (left at -1 when read)
    LandingPlatform platform;
    LandingGridSummary grid;
    std::size_t points = 0;           // of the input map or pass
    std::vector<std::string> files;   // the panels, LandingPanelFileNames()
    std::string source;               // the PLY file or the recording directory
    std::optional<PassSummary> pass;  // for a recording (its whole span, or one pass)
};

// The result of a zone found on a map of `points` points; `cell_rule` says how the cell size
// was chosen.
LandingZoneResult MakeLandingZoneResult(const LandingZone& zone, std::size_t points,
                                        const std::string& cell_rule, const std::string& source);
// The same for a recording's pass, with its flatness.
LandingZoneResult MakeLandingZoneResult(const LandingPass& pass, const std::string& cell_rule,
                                        const std::string& source);

// landing_zone.json: the result as JSON (2-space indent, keys sorted, numbers exact) and a line
// end. Throws sistr::Error naming the file when it cannot be written.
void WriteLandingZoneJson(const LandingZoneResult& result, const std::filesystem::path& file);
// Reads what WriteLandingZoneJson writes; throws sistr::Error naming the file and the field
// (as a JSON pointer, "/grid/cell_m") that is missing or of the wrong type.
LandingZoneResult ReadLandingZoneJson(const std::filesystem::path& file);

// scan_flatness.csv of a pass: t,sensor_x,sensor_y,sensor_z,flat,returns_beneath,slope_deg,
// max_residual_m, one row per scan, numbers exact. Throws sistr::Error naming the file.
void WriteScanFlatnessCsv(const LandingPass& pass, const std::filesystem::path& file);

}  // namespace sistr::landing
