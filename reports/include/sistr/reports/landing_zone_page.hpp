#pragma once
// landing_zone.html and its figures for `sistr lz`'s analysis (landing/landing_zone_run.hpp):
// per map or pass the six panels of the seed paper's Fig. 3 beside its landing_zone.json, and
// for a recording's pass the field test's hover scan and per-scan flatness (Fig. 8).
#include <filesystem>
#include <string>

#include "sistr/landing/landing_zone_run.hpp"

namespace sistr::reports {

// Draws every entry's figures into its directory (which IdentifyAndWrite made) and writes
// out_dir/landing_zone.html titled "Safe landing zone: INPUT_NAME". Throws sistr::Error when a
// figure or the page cannot be written.
void WriteLandingZonePage(const landing::LandingZoneRun& run, const std::filesystem::path& out_dir,
                          const std::string& input_name);

// "N returns from A m out, up to B m high", or "none": the obstacles beside the hover scan.
std::string SideObstaclesText(const landing::LandingPass::SideObstacles& side);

}  // namespace sistr::reports
