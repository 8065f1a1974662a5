#include "landing_site_selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

#include "hazard_clearance.hpp"
#include "hazard_search.hpp"
#include "landing_costs.hpp"
#include "site_margin_choice.hpp"

namespace sistr::landing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegPerRad = 180.0 / M_PI;

// Cells that sank earlier candidates, tried first: neighbouring windows share obstacles, so
// most candidates that fail fail on one of these at once, before the disc is scanned.
struct Witnesses {
    std::array<std::pair<int, int>, 16> cells{};
    std::size_t count = 0, next = 0;
    void Add(int r, int c) {
        cells[next] = {r, c};
        next = (next + 1) % cells.size();
        count = std::min(count + 1, cells.size());
    }
};

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
    char text[256];
    std::snprintf(text, sizeof text, format, a, b, c);
    return text;
}

// The windows the safety tests of eqs. (10)-(13) have not already ruled out, in the paper's
// order (cost, then lattice index), and what the tests found when none is left.
struct Candidates {
    std::vector<SiteCandidate> list;
    std::size_t whole = 0, level = 0;
    double least_slope = kInf, least_rms = kInf;
};

Candidates CollectCandidates(const ElevationGrid& grid, const PlaneFitMaps& planes,
                             const LandingPlatform& platform,
                             const std::vector<double>& clearance_m) {
    const double radius_m = 0.5 * platform.rotor_diameter_m;
    const double max_slope_rad = platform.max_slope_deg / kDegPerRad;
    Candidates out;
    for (std::size_t i = 0; i < planes.planes.size(); ++i) {
        const WindowPlane& plane = planes.planes[i];
        if (!plane.valid || !plane.full) continue;
        ++out.whole;
        const double slope = plane.IncidenceRad();
        out.least_slope = std::min(out.least_slope, slope);
        if (slope > max_slope_rad) continue;
        ++out.level;
        out.least_rms = std::min(out.least_rms, plane.rms_m);
        if (plane.rms_m > platform.max_roughness_m) continue;
        const int r = static_cast<int>(i) / planes.lattice_cols * planes.stride_cells;
        const int c = static_cast<int>(i) % planes.lattice_cols * planes.stride_cells;
        const double clearance = clearance_m[grid.Index(r, c)];
        out.list.push_back(
            {SiteCost(plane, platform) +
                 platform.clearance_weight * std::max(0.0, 1.0 - (clearance - radius_m) / radius_m),
             static_cast<int>(i)});
    }
    std::sort(out.list.begin(), out.list.end(), [](const SiteCandidate& a, const SiteCandidate& b) {
        return a.cost < b.cost || (a.cost == b.cost && a.lattice < b.lattice);
    });
    return out;
}

// The paper's rule: the first candidate whose rotor disc passes (or none), and the least of the
// discs' largest residuals it met on the way, for the reason when none passes.
std::optional<std::size_t> FirstSafeCandidate(const ElevationGrid& grid, const PlaneFitMaps& planes,
                                              const LandingPlatform& platform,
                                              const std::vector<SiteCandidate>& candidates,
                                              double& least_disc_residual) {
    const double radius_m = 0.5 * platform.rotor_diameter_m;
    Witnesses witnesses;
    const double k2 = (radius_m / grid.cell_m) * (radius_m / grid.cell_m);
    least_disc_residual = kInf;
    for (std::size_t i = 0; i < candidates.size(); ++i) {
        const int lattice = candidates[i].lattice;
        const int r = lattice / planes.lattice_cols * planes.stride_cells;
        const int c = lattice % planes.lattice_cols * planes.stride_cells;
        const WindowPlane& plane = planes.planes[static_cast<std::size_t>(lattice)];
        const SitePlane site(grid, plane, r, c);
        bool sunk = false;
        for (std::size_t w = 0; w < witnesses.count && !sunk; ++w) {
            const auto [wr, wc] = witnesses.cells[w];
            const double d2 = double(wr - r) * (wr - r) + double(wc - c) * (wc - c);
            sunk = d2 <= k2 && site.Residual(wr, wc) > platform.max_roughness_m;
        }
        if (sunk) continue;
        const double worst = DiscMaxResidual(grid, plane, r, c, radius_m);
        least_disc_residual = std::min(least_disc_residual, worst);
        if (worst <= platform.max_roughness_m) return i;
        // Remember the cell that broke the limit, for the candidates after this one.
        const int k = static_cast<int>(std::floor(radius_m / grid.cell_m));
        for (int dr = -k; dr <= k; ++dr) {
            for (int dc = -k; dc <= k; ++dc) {
                if (dr * dr + dc * dc <= k2 &&
                    site.Residual(r + dr, c + dc) > platform.max_roughness_m) {
                    witnesses.Add(r + dr, c + dc);
                    dr = k + 1;
                    break;
                }
            }
        }
    }
    return std::nullopt;
}

LandingSite SiteOf(const ElevationGrid& grid, const PlaneFitMaps& planes,
                   const LandingPlatform& platform, const SiteCandidate& candidate,
                   const std::vector<double>& clearance_m) {
    const double radius_m = 0.5 * platform.rotor_diameter_m;
    const int r = candidate.lattice / planes.lattice_cols * planes.stride_cells;
    const int c = candidate.lattice % planes.lattice_cols * planes.stride_cells;
    const WindowPlane& plane = planes.planes[static_cast<std::size_t>(candidate.lattice)];
    LandingSite site;
    site.found = true;
    site.row = r;
    site.col = c;
    site.x_m = grid.CellX(c);
    site.y_m = grid.CellY(r);
    site.z_m = plane.z_centre_m;
    site.cost = candidate.cost;
    site.slope_deg = plane.IncidenceRad() * kDegPerRad;
    site.roughness_m = DiscMaxResidual(grid, plane, r, c, radius_m);
    site.rms_roughness_m = plane.rms_m;
    site.margin_m =
        HazardMargin(grid, plane, r, c, radius_m, platform.max_roughness_m, site.margin_to);
    site.clearance_m = clearance_m[grid.Index(r, c)];
    return site;
}

std::string NoSiteReason(const LandingPlatform& platform, const Candidates& candidates,
                         double least_disc_residual) {
    const std::string rotor = Format("no site fits the %.2f m rotor: ", platform.rotor_diameter_m);
    if (candidates.whole == 0) {
        return rotor + "no rotor-sized window of the map is free of unknown cells";
    }
    if (candidates.level == 0) {
        return rotor + Format("every whole window is steeper than %.1f deg (least %.2f deg)",
                              platform.max_slope_deg, candidates.least_slope * kDegPerRad);
    }
    if (candidates.list.empty()) {
        return rotor + Format("every level window is rougher than %.3f m RMS (least %.4f m)",
                              platform.max_roughness_m, candidates.least_rms);
    }
    if (!std::isfinite(least_disc_residual)) {
        return rotor + Format("every candidate disc has a cell more than %.3f m off its plane",
                              platform.max_roughness_m);
    }
    return rotor +
           Format(
               "every candidate disc has a cell more than %.3f m off its plane (least worst "
               "%.4f m)",
               platform.max_roughness_m, least_disc_residual);
}

}  // namespace

double DiscMaxResidual(const ElevationGrid& grid, const WindowPlane& plane, int r, int c,
                       double radius_m) {
    const int k = static_cast<int>(std::floor(radius_m / grid.cell_m));
    if (r - k < 0 || c - k < 0 || r + k >= grid.rows || c + k >= grid.cols) return kInf;
    const double k2 = (radius_m / grid.cell_m) * (radius_m / grid.cell_m);
    const SitePlane site(grid, plane, r, c);
    double worst = 0.0;
    for (int dr = -k; dr <= k; ++dr) {
        for (int dc = -k; dc <= k; ++dc) {
            if (dr * dr + dc * dc > k2) continue;
            if (!grid.Known(r + dr, c + dc)) return kInf;
            worst = std::max(worst, site.Residual(r + dr, c + dc));
        }
    }
    return worst;
}

double HazardMargin(const ElevationGrid& grid, const WindowPlane& plane, int r, int c,
                    double radius_m, double max_residual_m, std::string& what) {
    // The grid's edge: the first cell beyond it is unknown.
    double nearest_cells =
        std::min({r + 1.0, c + 1.0, double(grid.rows - r), double(grid.cols - c)});
    what = "map edge";
    const SitePlane site(grid, plane, r, c);
    for (int rr = 0; rr < grid.rows; ++rr) {
        const double dr = rr - r;
        if (std::abs(dr) >= nearest_cells) continue;
        for (int cc = 0; cc < grid.cols; ++cc) {
            const double dc = cc - c;
            const double d2 = dr * dr + dc * dc;
            if (d2 >= nearest_cells * nearest_cells) continue;
            if (!grid.Known(rr, cc)) {
                nearest_cells = std::sqrt(d2), what = "unknown cell";
            } else if (site.Residual(rr, cc) > max_residual_m) {
                nearest_cells = std::sqrt(d2), what = "cell off the plane";
            }
        }
    }
    return nearest_cells * grid.cell_m - radius_m;
}

LandingSite SelectLandingSite(const ElevationGrid& grid, const PlaneFitMaps& planes,
                              const LandingPlatform& platform) {
    const std::vector<double> clearance_m = HazardClearanceM(grid, planes, platform);
    const Candidates candidates = CollectCandidates(grid, planes, platform, clearance_m);
    double least_disc_residual = kInf;
    const std::optional<std::size_t> first_safe =
        FirstSafeCandidate(grid, planes, platform, candidates.list, least_disc_residual);
    if (!first_safe) {
        LandingSite none;
        none.reason = NoSiteReason(platform, candidates, least_disc_residual);
        return none;
    }
    const std::size_t chosen =
        MostMarginCandidate(grid, planes, platform, candidates.list, *first_safe);
    return SiteOf(grid, planes, platform, candidates.list[chosen], clearance_m);
}

}  // namespace sistr::landing
