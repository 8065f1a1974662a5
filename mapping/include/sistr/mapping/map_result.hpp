#pragma once
// The result `sistr map` writes for one recording: map.json (format sistr-map/1,
// docs/mapping.md). It holds what a reader of the result needs (the alignment and its time per
// stage, the files beside it, the elevation image's grid, the evaluation when the recording
// allows one), not the poses or points, which poses.csv and map.ply hold. World frame W, metres,
// seconds, radians.
#include <cstddef>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sistr/mapping/mapping.hpp"
#include "sistr/mapping/mapping_evaluation.hpp"
#include "sistr/mapping/mapping_outputs.hpp"
#include "sistr/mapping/mapping_run.hpp"

namespace sistr::mapping {

inline constexpr const char* kMapFormat = "sistr-map/1";

// The files written beside map.json, by name (the report's page and figures included, named here
// so that the result lists them without drawing them).
struct MapFiles {
    std::string poses = "poses.csv";
    std::string cloud = "map.ply";
    std::string elevation_png = "elevation.png";
    std::string elevation_tiff = "elevation.tiff";
    std::string report = "map.html";
    std::string report_before_png = "map_before.png";
    std::string report_after_png = "map_after.png";
};

struct MapTiming {
    double pair_search_s = 0.0, association_s = 0.0, optimisation_s = 0.0;
    double link_search_s = 0.0;
    double total_s = 0.0;         // wall time of the alignment
    double scans_per_s = 0.0;     // scans / total_s (0 when total_s is 0)
    double patch_search_s = 0.0;  // finding the surface patches, every round
};

// A link between non-consecutive scans as map.json lists it: the scans' times and their aligned
// carriage positions (x, y in W), for the report's drawing of the loops.
struct LinkSummary {
    ScanLink link;
    double t_a = 0.0, t_b = 0.0;
    double x_a = 0.0, y_a = 0.0, x_b = 0.0, y_b = 0.0;
};

// The alignment as `sistr map` and `sistr map-eval` report it: map.json's top-level "scans",
// "config", "converged", "iterations", "pairs_reoriented", "links", "timing" and "warnings".
struct AlignmentSummary {
    std::size_t scans = 0;
    // As written: the keys of map.json's "config"; the others keep MappingConfig's defaults when
    // read. pair_search_rad is 0 for a 6-DOF map (it searches no pairs).
    MappingConfig config;
    bool converged = false;
    std::vector<MappingIteration> iterations;
    std::size_t pairs_reoriented = 0;
    std::size_t consecutive_pairs = 0;   // (t-1, t) with an eq. 3 term
    std::size_t surface_patches = 0;     // planes shared by the scans that see them
    std::size_t patch_observations = 0;  // scans' shares of them
    std::vector<LinkSummary> links;      // the non-consecutive ones, rejected included
    MapTiming timing;
    std::vector<std::string> warnings;
};

// The elevation image's grid (mapping_outputs.hpp) and its grey scale's range.
struct ElevationSummary {
    double cell_m = 0.0;
    int cols = 0, rows = 0;
    double origin_x_m = 0.0, origin_y_m = 0.0;
    double z_min_m = 0.0, z_max_m = 0.0;
};

template <typename T>
struct BeforeAfter {
    T before, after;  // on the measured poses, and on the aligned ones
};

// Against what the recording allows, read after the mapper finished: the encoder poses without
// the noise `sistr map` added, and the scene's surfaces.
struct MapEvaluation {
    std::optional<BeforeAfter<PoseError>> pose_error_vs_encoders;
    std::optional<BeforeAfter<MapError>> map_error_vs_scene;
};

// Occupied cells of a 5 cm grid (mapping_evaluation.hpp's OccupiedCells) of the map on the
// measured poses and on the aligned ones: fewer is crisper.
struct MapSharpness {
    double cell_m = 0.05;
    bool planar = false;  // an x-y grid; else x-y-z
    std::size_t before = 0, after = 0;
};

struct MapResult {
    std::string recording;  // the recording directory mapped
    AlignmentSummary alignment;
    std::size_t points = 0;  // of map.ply
    MapFiles files;
    ElevationSummary elevation;
    MapSharpness sharpness;
    std::optional<PositionNoise> added_position_noise;
    MapEvaluation evaluation;
};

AlignmentSummary SummariseAlignment(const MappedRecording& mapped);
// The alignment's keys of map.json as a JSON object (also `sistr map-eval`'s "mapping").
nlohmann::json AlignmentSummaryJson(const AlignmentSummary& alignment);

// map.json: the result as JSON (2-space indent, keys sorted, numbers exact) and a line end.
// Throws sistr::Error naming the file when it cannot be written.
void WriteMapJson(const MapResult& result, const std::filesystem::path& file);
// Reads what WriteMapJson writes; throws sistr::Error naming the file and the field (as a JSON
// pointer, "/timing/total_s") that is missing or of the wrong type.
MapResult ReadMapJson(const std::filesystem::path& file);

}  // namespace sistr::mapping
