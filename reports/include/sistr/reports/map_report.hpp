#pragma once
// map.html for `sistr map`: its result (mapping/map_result.hpp) as a page (the alignment and its
// time per stage, the before/after error table of the seed paper's Fig. 2 when the recording
// allows one, eq. 5 per iteration, warnings, the configuration), with the elevation before
// alignment (on the measured poses) and after it drawn over one colour range.
#include <filesystem>

#include "sistr/mapping/map_result.hpp"
#include "sistr/mapping/mapping_outputs.hpp"

namespace sistr::reports {

// Writes the page and its two figures into out_dir (which must exist), under the names of
// result.files. Throws sistr::Error when a file cannot be written.
void WriteMapReport(const std::filesystem::path& out_dir, const mapping::MapResult& result,
                    const mapping::ElevationMap& elevation_before,
                    const mapping::ElevationMap& elevation_after);

}  // namespace sistr::reports
