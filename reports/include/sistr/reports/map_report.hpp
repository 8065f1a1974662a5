#pragma once
// map.html for `sistr map`: its map.json summary as a page (the alignment and its time per stage,
// the before/after error table of the seed paper's Fig. 2 when the recording allows one, eq. 5
// per iteration, warnings, the configuration), with the elevation before alignment (on the
// measured poses) and after it drawn over one colour range.
#include <filesystem>
#include <nlohmann/json.hpp>

#include "sistr/reports/landing_figures.hpp"

namespace sistr::reports {

struct MapReportFiles {
    std::string page = "map.html";
    std::string before = "map_before.png";
    std::string after = "map_after.png";
};

// Writes the two figures and the page into out_dir (which must exist). `summary` is map.json's
// content (docs/mapping.md); a field it lacks is an Error naming it.
MapReportFiles WriteMapReport(const std::filesystem::path& out_dir, const nlohmann::json& summary,
                              const LandingRaster& elevation_before,
                              const LandingRaster& elevation_after);

}  // namespace sistr::reports
