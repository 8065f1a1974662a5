#pragma once
// The latest LMS200 scan as the console shows it. ConsoleScan is what the sensor's logging thread
// hands over (a fixed-size copy, so handing it over never allocates); ScanView is what the page
// draws, worked out from it on the console's own thread by the run's describer (the flatness
// check of the seed paper's Fig. 8, in the CLI: the console links core only).
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace sistr::console {

// The LMS200's most beams: 100 deg at 0.25 deg.
inline constexpr std::size_t kMaxScanBeams = 401;

// The LMS link as the logger counts it, from the run's start.
struct LinkCounters {
    std::uint64_t scans = 0;  // recorded
    std::uint64_t crc_failures = 0;
    std::uint64_t dropped_scans = 0;  // gaps in the unit's scan counter
    std::uint64_t garbage_bytes = 0;  // bytes between telegrams that were none
};

struct ConsoleScan {
    double t_s = 0.0;  // on the run's clock
    std::size_t beams = 0;
    std::array<std::int32_t, kMaxScanBeams> ranges{};  // recording units, 0 = no return
    LinkCounters link;
};

// Per beam, what the page colours it by.
enum class BeamClass : char {
    kNoReturn = 'n',
    kFlatBeneath = 'f',   // beneath the aircraft, and the scan passed the flatness check: green
    kBeneath = 'b',       // beneath the aircraft, the scan not flat
    kAboveGround = 'a',   // above the ground line: an obstacle, or smoke the beam reflected off
    kGroundBeside = 'g',  // on the ground line, beyond the rotor
};

struct ScanView {
    double t_s = 0.0;
    double start_deg = 0.0;  // beam i's angle in the scan plane: start_deg + i res_deg
    double res_deg = 0.0;
    std::vector<double> ranges_m;  // per beam; 0 = no return
    // Per beam, the return in the rig frame W within the scan's vertical plane: across the scan
    // from below the sensor (m, +y of S levelled) and height (m); NaN for no return.
    std::vector<double> across_m;
    std::vector<double> height_m;
    std::string classes;  // one BeamClass per beam
    bool flat = false;    // the area beneath the aircraft is flat enough to land
    std::string why;      // the failed test when not flat
    double sensor_height_m = 0.0;
    double half_width_m = 0.0;  // the rotor's radius: the area judged
};

}  // namespace sistr::console
