#include "site_margin_choice.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <optional>

#include "hazard_clearance.hpp"
#include "hazard_search.hpp"

namespace sistr::landing {
namespace {

// The margin of LandingSite::margin_m (the rim to the nearest hazard, m) from that hazard's
// squared distance in cells, counted up to `cap_m`; no hazard within the search: the cap.
struct MarginScale {
    double cell_m, radius_m, cap_m;
    double Capped(std::optional<long> squared) const {
        if (!squared) return cap_m;
        return std::min(std::sqrt(double(*squared)) * cell_m - radius_m, cap_m);
    }
    // The largest squared distance whose margin is short of `at_least` (below it, or at it too
    // when `strictly`), by the same arithmetic as Capped; -1 when there is none.
    long ShortSquared(double at_least, bool strictly) const {
        assert(at_least < cap_m);  // else every distance would be short
        auto short_of = [&](long n) {
            const double m = Capped(n);
            return strictly ? m <= at_least : m < at_least;
        };
        const double cells = (radius_m + std::min(at_least, cap_m)) / cell_m;
        long n = cells > 0.0 ? static_cast<long>(cells * cells) + 2 : 0;
        while (n >= 0 && !short_of(n)) --n;
        while (short_of(n + 1)) ++n;
        return n;
    }
};

}  // namespace

std::size_t MostMarginCandidate(const ElevationGrid& grid, const PlaneFitMaps& planes,
                                const LandingPlatform& platform,
                                const std::vector<SiteCandidate>& candidates,
                                std::size_t first_safe) {
    const double radius_m = 0.5 * platform.rotor_diameter_m;
    const MarginScale scale{grid.cell_m, radius_m, radius_m};
    // A disc cell is one within D / 2 of the centre, as DiscMaxResidual has it.
    const double disc_squared = (radius_m / grid.cell_m) * (radius_m / grid.cell_m);
    HazardSearch search(grid, platform.max_roughness_m,
                        (radius_m + scale.cap_m) / grid.cell_m + 1.0);
    auto site_of = [&](std::size_t i) {
        const int lattice = candidates[i].lattice;
        return SitePlane(grid, planes.planes[static_cast<std::size_t>(lattice)],
                         lattice / planes.lattice_cols * planes.stride_cells,
                         lattice % planes.lattice_cols * planes.stride_cells);
    };
    // The margin of candidate i if its disc passes and the margin reaches `at_least` (else
    // nothing); a witness nearer than that settles it without a search.
    auto margin_of = [&](std::size_t i, double at_least, bool strictly) -> std::optional<double> {
        const SitePlane site = site_of(i);
        auto short_of = [&](double m) { return strictly ? m <= at_least : m < at_least; };
        // A hazard no farther than short_squared cells leaves the margin short.
        const long short_squared = scale.ShortSquared(at_least, strictly);
        if (search.WitnessWithin(site, short_squared) || search.HazardWithin(site, short_squared))
            return std::nullopt;
        const std::optional<long> nearest = search.NearestSquared(site, short_squared);
        if (nearest && double(*nearest) <= disc_squared) return std::nullopt;  // the disc fails
        const double m = scale.Capped(nearest);
        if (short_of(m)) return std::nullopt;
        return m;
    };

    const std::optional<double> first_margin = margin_of(first_safe, -INFINITY, false);
    assert(first_margin);
    // As much margin as counts: no site can do better, and none before it costs less.
    if (*first_margin >= scale.cap_m) return first_safe;
    double best = *first_margin;
    // The largest margin of any safe site: candidates in order of a bound on their margin (the
    // nearest unknown cell or the edge, hazards whatever the plane), until no bound is above the
    // best margin found.
    const std::vector<double> unknown_m = UnknownClearanceM(grid);
    auto bound_of = [&](std::size_t i) {
        const SitePlane site = site_of(i);
        return std::min(unknown_m[grid.Index(site.Row(), site.Col())] - radius_m, scale.cap_m);
    };
    std::vector<std::pair<double, std::size_t>> by_bound;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const double bound = bound_of(i);
        if (bound > best) by_bound.emplace_back(bound, i);
    }
    std::sort(by_bound.begin(), by_bound.end(), [&](const auto& a, const auto& b) {
        return a.first > b.first ||
               (a.first == b.first && candidates[a.second].lattice < candidates[b.second].lattice);
    });
    for (const auto& [bound, i] : by_bound) {
        if (bound <= best) break;
        if (const std::optional<double> m = margin_of(i, best, true)) best = *m;
    }

    // Margins within a cell of the largest are the same to the grid's resolution: of those
    // sites the cheapest, in the paper's order (candidates before first_safe fail their disc).
    const double enough = best - grid.cell_m;
    if (*first_margin >= enough) return first_safe;
    for (std::size_t i = first_safe + 1; i < candidates.size(); ++i) {
        if (bound_of(i) < enough) continue;
        if (margin_of(i, enough, false)) return i;
    }
    assert(false && "the site of the largest margin is among the candidates");
    return first_safe;
}

}  // namespace sistr::landing
