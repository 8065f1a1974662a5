#pragma once
// `sistr map`'s job as one call: align a recording (mapping_run.hpp), write poses.csv, map.ply,
// elevation.png/.tiff and map.json into a directory, evaluate what the recording allows (after
// the mapper finished), and hand back the result with the two elevation maps the report draws.
#include <filesystem>

#include "sistr/mapping/map_result.hpp"
#include "sistr/mapping/mapping_outputs.hpp"
#include "sistr/mapping/mapping_run.hpp"

namespace sistr::mapping {

struct MapJobOptions {
    MappingOverrides overrides;
    PositionNoise noise;  // added to the encoder positions first (Fig. 2); sigma 0: none
    double cell_m = 0.0;  // the elevation image's cell; 0: DefaultElevationCell of the dof
};

struct WrittenMap {
    MappedRecording mapped;
    MapResult result;
    ElevationMap elevation_before;  // on the measured poses, on the aligned map's cell
    ElevationMap elevation_after;
};

// Creates out_dir; files in it are replaced. Throws sistr::Error for anything MapRecording
// refuses and for a file that cannot be written.
WrittenMap MapAndWrite(const std::filesystem::path& recording_dir, const MapJobOptions& options,
                       const std::filesystem::path& out_dir);

}  // namespace sistr::mapping
