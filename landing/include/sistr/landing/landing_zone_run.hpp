#pragma once
// `sistr lz`'s analysis as one call: a PLY map, or a recording (the whole of it and each pass
// between the given split times), each to a LandingZoneResult written as landing_zone.json in
// its own directory, with what the report's figures draw. Seed paper section 2.2, Fig. 3, and
// the field test's per-scan flatness (section 5, Fig. 8) for a recording.
#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sistr/landing/landing_pass.hpp"
#include "sistr/landing/landing_zone.hpp"
#include "sistr/landing/landing_zone_result.hpp"

namespace sistr::landing {

struct LandingZoneOptions {
    // config.cell_m empty: eq. (6) from a recording's scanner; for a map, which carries no
    // scanner, the rotor diameter / map_cells_per_rotor.
    LandingZoneConfig config;
    double map_cells_per_rotor = 40.0;
    std::vector<double> split_at_s;  // a recording: a new pass starts at each of these times
    bool split_at_events = false;    // a recording: and wherever its run.events change the air
};

// One map or pass analysed: its result and what the figures need.
struct LandingZoneEntry {
    std::string title;          // the map's file name, or "LABEL (t A-B s)" for a pass
    std::filesystem::path dir;  // where its landing_zone.json (and figures) go
    LandingZoneResult result;
    std::vector<Eigen::Vector3d> points_w;
    LandingZone zone;                 // of a map (a pass holds its own)
    std::optional<LandingPass> pass;  // of a recording
    const LandingZone& Zone() const { return pass ? pass->zone : zone; }
};

struct LandingZoneRun {
    std::vector<LandingZoneEntry> entries;  // a map; or the whole recording, then its passes
    ScanFlatnessConfig flatness;            // the per-scan check's limits (a recording)
};

// The PLY map `input` names (a .ply file, or a directory holding map.ply); none for a
// recording directory.
std::optional<std::filesystem::path> PlyMapOf(const std::filesystem::path& input);

// Analyses `input` (a PLY map as PlyMapOf finds it, else a recording directory) and writes each
// entry's landing_zone.json, and a pass's scan_flatness.csv, into out_dir (the whole map or
// recording) and out_dir/pass-N/ (pass N of a split recording), creating them. Throws
// sistr::Error naming the option, file or pass that is wrong.
LandingZoneRun IdentifyAndWrite(const std::filesystem::path& input,
                                const LandingZoneOptions& options,
                                const std::filesystem::path& out_dir);

}  // namespace sistr::landing
