#pragma once
// The mapper on a whole recording directory, as `sistr map`, `sistr map-eval` and the landing
// zones use it: read the recording without its scene, optionally add the seed paper's position
// noise to the encoder poses, choose 6-DOF or planar, align (mapping.hpp).
//
//   const MappedRecording mapped = MapRecording(dir);
//   mapped.result.poses                                   // corrected carriage pose per scan
//   WorldPoints(mapped.source.input, mapped.result.poses) // the map in W
#include <cstdint>
#include <filesystem>
#include <optional>

#include "sistr/mapping/mapping.hpp"
#include "sistr/mapping/mapping_recording.hpp"

namespace sistr::mapping {

// Command-line overrides of the configuration's defaults (MappingConfig::Rotorcraft() for 6-DOF,
// PlanarOdometry() for planar); unset keeps the default.
struct MappingOverrides {
    std::optional<MappingDof>
        dof;  // unset: planar when the recording is level (mapping_recording.hpp)
    std::optional<MappingLinks> links;
    std::optional<int> link_every, links_per_scan;
    std::optional<double> link_max_distance_m, link_min_overlap, link_min_gap_s;
    std::optional<double> patch_root_m;
    std::optional<bool> use_pose_prior;
    std::optional<double> prior_sd_m, prior_sd_rad;
    std::optional<double> differential_sd_m, differential_sd_rad;
    std::optional<double> point_sd_m, point_normal_sd_m, alpha, nll_tolerance, pair_search_rad;
    std::optional<int> point_stride, max_iterations;
};

struct PositionNoise {  // added to the encoder positions before mapping (Fig. 2); sigma 0: none
    double sigma_m = 0.0;
    double tau_s = 0.0;
    std::uint64_t seed = 1;
};

struct MappedRecording {
    recording::Recording recording;   // as read (scene not read); gantry with the noise, if any
    RecordingMappingInput source;     // y_t (noisy, if asked) and the scans' points
    std::vector<Pose> clean_encoder;  // the encoder poses at the scans before noise was added
    MappingConfig config;
    MappingResult result;
    double total_s = 0.0;  // wall time of AlignScans
};

MappingConfig ConfigFor(MappingDof dof, const MappingOverrides& overrides);

// Throws sistr::Error for anything ReadRecording or AlignScans refuses.
MappedRecording MapRecording(const std::filesystem::path& dir,
                             const MappingOverrides& overrides = {},
                             const PositionNoise& noise = {});

}  // namespace sistr::mapping
