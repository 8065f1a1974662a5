#pragma once
// Choosing the site: the lowest-cost window whose whole rotor disc is safe.
#include <string>

#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

// Candidates are the lattice windows that are whole (no unknown cell, inside the grid), no
// steeper than the platform allows and with an RMS residual within its roughness limit; the
// safe ones are those whose largest residual over the rotor disc (every cell within D / 2 of the
// centre, against the window's own plane) is within the limit. Of the safe sites, the one with
// the most margin to the nearest hazard (HazardMargin, counted up to D / 2), margins within one
// cell of the largest counted equal and the lowest cost of those taken: site cost plus the
// clearance term (LandingPlatform::clearance_weight), then the lower lattice index
// (site_margin_choice.hpp; docs/landing-zones.md, step 9).
LandingSite SelectLandingSite(const ElevationGrid& grid, const PlaneFitMaps& planes,
                              const LandingPlatform& platform);

// Largest |z - plane| over the cells within radius_m of (r, c), against the plane of the window
// centred there; +infinity if one of them is unknown or off the grid.
double DiscMaxResidual(const ElevationGrid& grid, const WindowPlane& plane, int r, int c,
                       double radius_m);

// From the rim of the disc of radius_m around (r, c) to the nearest hazard: a cell that is
// unknown, or off the site's plane by more than max_residual_m, or the grid's edge.
// `what` names the nearest hazard ("map edge", "unknown cell", "cell off the plane").
double HazardMargin(const ElevationGrid& grid, const WindowPlane& plane, int r, int c,
                    double radius_m, double max_residual_m, std::string& what);

}  // namespace sistr::landing
