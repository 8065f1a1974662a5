#pragma once
// Among the safe sites, the one with the most margin to the nearest hazard (docs/landing-zones.md,
// step 9): margins are counted up to one rotor radius beyond the disc's rim, the largest wins,
// and those within one cell of it are equally clear, the lowest cost of them taken.
#include <cstddef>
#include <vector>

#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

struct SiteCandidate {
    double cost;  // LandingCosts::site plus the clearance term
    int lattice;  // index into PlaneFitMaps::planes
};

// candidates: the whole, level and smooth enough windows in the order of the paper's rule (cost,
// then lattice index); first_safe: the first of them whose rotor disc passes (SelectLandingSite
// found it). Returns the index in `candidates` of the site.
std::size_t MostMarginCandidate(const ElevationGrid& grid, const PlaneFitMaps& planes,
                                const LandingPlatform& platform,
                                const std::vector<SiteCandidate>& candidates,
                                std::size_t first_safe);

}  // namespace sistr::landing
