#pragma once
// The seed paper's field-test check (section 5, Fig. 8): "simple software ... evaluated the area
// directly beneath the helicopter to determine if it was flat; when the area was flat enough
// for the helicopter to land, the software displayed the scan as being green".
//
// For one scan in W: s is the horizontal distance across the scan line from below the sensor
// (m, positive toward the sensor's left, +y of S), z the height (m). The returns with
// |s| <= half_width_m are the area beneath the aircraft; a line z = a s + b is fitted to them
// by least squares; the area is flat when enough beams returned, the line is no steeper than
// max_slope_deg and no return is farther than max_residual_m from it.
#include <string>
#include <vector>

#include "sistr/landing/landing_point_cloud.hpp"

namespace sistr::landing {

struct ScanFlatnessConfig {
    double half_width_m = 1.0;  // the rotor's radius (SR100: 2 m rotor)
    double max_slope_deg = 10.0;
    double max_residual_m = 0.10;
    int min_points = 10;  // returns beneath the aircraft needed to judge at all
};

struct ScanFlatness {
    double t = 0.0;
    bool flat = false;
    std::string why;  // the failed test, when not flat
    int points_beneath = 0;
    double slope_deg = 0.0;
    double max_residual_m = 0.0;
    double line_a = 0.0, line_b = 0.0;  // z = a s + b, the ground line beneath
    std::vector<double> s_m;            // every return of the scan: across-scan offset
    std::vector<double> z_m;            // and height
    // Per return: more than max_residual_m above the ground line extended across the scan (an
    // obstacle, or smoke the beam reflected off).
    std::vector<unsigned char> above_ground;
};

ScanFlatness CheckScanFlatness(const ProjectedScan& scan, const ScanFlatnessConfig& config = {});

}  // namespace sistr::landing
