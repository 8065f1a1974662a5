#pragma once
// The cost maps of Fig. 3 (d-f) and the per-site cost the selection ranks by.
#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

// Into `costs`, reusing its buffers.
void ComputeLandingCosts(const ElevationGrid& grid, const PlaneFitMaps& planes,
                         const LandingPlatform& platform, LandingCosts& costs);

// The cost of a site on this plane (NaN unless the window is whole).
double SiteCost(const WindowPlane& plane, const LandingPlatform& platform);

}  // namespace sistr::landing
