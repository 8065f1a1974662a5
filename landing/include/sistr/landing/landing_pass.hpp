#pragma once
// One pass of a recording over a landing area (the seed paper's field test, section 5, Fig. 8):
// the per-scan flatness check along the pass and, over the whole pass, the landing-zone map.
// A recording may hold several passes (clear air, then smoke): it is split at given times.
#include <optional>
#include <string>
#include <vector>

#include "sistr/landing/landing_point_cloud.hpp"
#include "sistr/landing/landing_scan_flatness.hpp"
#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

struct LandingPass {
    std::string label;
    double t_from_s = 0.0, t_to_s = 0.0;  // first and last scan times
    RecordingPointCloud cloud;
    LandingZone zone;
    std::vector<ScanFlatness> flatness;  // one per scan of `cloud`
    // The middle scan of the longest stretch where the sensor hovered (moved under 2 cm in 0.5 s):
    // the scan over the landing area. The last scan when it never hovered.
    std::size_t hover_scan = 0;
    // The hover scan's above-ground returns outside the area beneath, on the sensor's left
    // (s > 0) and right: what the field test's operator saw as obstacles beside the site.
    struct SideObstacles {
        int returns = 0;
        double nearest_m = 0.0;  // least |s| of them (0 when there are none)
        double tallest_m = 0.0;  // most height above the ground line
    };
    SideObstacles hover_left, hover_right;
    std::size_t FlatScans() const;
};

// Scans split at the times (sorted; each time starts a new pass). Empty passes are dropped.
std::vector<RecordingPointCloud> SplitAtTimes(const RecordingPointCloud& cloud,
                                              const std::vector<double>& times_s);

// The cell size, unless config gives one, follows eq. (6) from the pass's mean range and the
// scanner's resolution. Throws sistr::Error as FindLandingZone does, or for a pass without
// returns.
LandingPass AnalyseLandingPass(RecordingPointCloud cloud, LandingZoneConfig config,
                               const ScanFlatnessConfig& flatness, std::string label);

// The times of recording.json's run.events of kind "obscurant" (written by `sistr run` when the
// air changes), sorted; none for a recording from elsewhere.
std::vector<double> ObscurantEventTimes(const std::filesystem::path& recording_dir);

}  // namespace sistr::landing
