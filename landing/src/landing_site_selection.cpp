#include "landing_site_selection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <string>

#include "hazard_clearance.hpp"
#include "landing_costs.hpp"

namespace sistr::landing {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegPerRad = 180.0 / M_PI;

double Residual(const ElevationGrid& grid, const WindowPlane& plane, int r, int c, int rr, int cc) {
    return std::abs(grid.At(rr, cc) -
                    plane.SmoothedZ((cc - c) * grid.cell_m, (rr - r) * grid.cell_m));
}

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

}  // namespace

double DiscMaxResidual(const ElevationGrid& grid, const WindowPlane& plane, int r, int c,
                       double radius_m) {
    const int k = static_cast<int>(std::floor(radius_m / grid.cell_m));
    if (r - k < 0 || c - k < 0 || r + k >= grid.rows || c + k >= grid.cols) return kInf;
    const double k2 = (radius_m / grid.cell_m) * (radius_m / grid.cell_m);
    double worst = 0.0;
    for (int dr = -k; dr <= k; ++dr) {
        for (int dc = -k; dc <= k; ++dc) {
            if (dr * dr + dc * dc > k2) continue;
            if (!grid.Known(r + dr, c + dc)) return kInf;
            worst = std::max(worst, Residual(grid, plane, r, c, r + dr, c + dc));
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
    for (int rr = 0; rr < grid.rows; ++rr) {
        const double dr = rr - r;
        if (std::abs(dr) >= nearest_cells) continue;
        for (int cc = 0; cc < grid.cols; ++cc) {
            const double dc = cc - c;
            const double d2 = dr * dr + dc * dc;
            if (d2 >= nearest_cells * nearest_cells) continue;
            if (!grid.Known(rr, cc)) {
                nearest_cells = std::sqrt(d2), what = "unknown cell";
            } else if (Residual(grid, plane, r, c, rr, cc) > max_residual_m) {
                nearest_cells = std::sqrt(d2), what = "cell off the plane";
            }
        }
    }
    return nearest_cells * grid.cell_m - radius_m;
}

LandingSite SelectLandingSite(const ElevationGrid& grid, const PlaneFitMaps& planes,
                              const LandingPlatform& platform) {
    const double radius_m = 0.5 * platform.rotor_diameter_m;
    const double max_slope_rad = platform.max_slope_deg / kDegPerRad;
    struct Candidate {
        double cost;
        int lattice;
    };
    const std::vector<double> clearance_m = HazardClearanceM(grid, planes, platform);
    std::vector<Candidate> candidates;
    std::size_t whole = 0, level = 0;
    double least_slope = kInf, least_rms = kInf;
    for (std::size_t i = 0; i < planes.planes.size(); ++i) {
        const WindowPlane& plane = planes.planes[i];
        if (!plane.valid || !plane.full) continue;
        ++whole;
        const double slope = plane.IncidenceRad();
        least_slope = std::min(least_slope, slope);
        if (slope > max_slope_rad) continue;
        ++level;
        least_rms = std::min(least_rms, plane.rms_m);
        if (plane.rms_m > platform.max_roughness_m) continue;
        const int r = static_cast<int>(i) / planes.lattice_cols * planes.stride_cells;
        const int c = static_cast<int>(i) % planes.lattice_cols * planes.stride_cells;
        const double clearance = clearance_m[grid.Index(r, c)];
        candidates.push_back(
            {SiteCost(plane, platform) +
                 platform.clearance_weight * std::max(0.0, 1.0 - (clearance - radius_m) / radius_m),
             static_cast<int>(i)});
    }
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.cost < b.cost || (a.cost == b.cost && a.lattice < b.lattice);
    });

    Witnesses witnesses;
    const double k2 = (radius_m / grid.cell_m) * (radius_m / grid.cell_m);
    double least_disc_residual = kInf;
    for (const Candidate& candidate : candidates) {
        const int r = candidate.lattice / planes.lattice_cols * planes.stride_cells;
        const int c = candidate.lattice % planes.lattice_cols * planes.stride_cells;
        const WindowPlane& plane = planes.planes[static_cast<std::size_t>(candidate.lattice)];
        bool sunk = false;
        for (std::size_t w = 0; w < witnesses.count && !sunk; ++w) {
            const auto [wr, wc] = witnesses.cells[w];
            const double d2 = double(wr - r) * (wr - r) + double(wc - c) * (wc - c);
            sunk = d2 <= k2 && Residual(grid, plane, r, c, wr, wc) > platform.max_roughness_m;
        }
        if (sunk) continue;
        const double worst = DiscMaxResidual(grid, plane, r, c, radius_m);
        least_disc_residual = std::min(least_disc_residual, worst);
        if (worst > platform.max_roughness_m) {
            // Remember the cell that broke the limit, for the candidates after this one.
            const int k = static_cast<int>(std::floor(radius_m / grid.cell_m));
            for (int dr = -k; dr <= k; ++dr) {
                for (int dc = -k; dc <= k; ++dc) {
                    if (dr * dr + dc * dc <= k2 &&
                        Residual(grid, plane, r, c, r + dr, c + dc) > platform.max_roughness_m) {
                        witnesses.Add(r + dr, c + dc);
                        dr = k + 1;
                        break;
                    }
                }
            }
            continue;
        }
        LandingSite site;
        site.found = true;
        site.row = r;
        site.col = c;
        site.x_m = grid.CellX(c);
        site.y_m = grid.CellY(r);
        site.z_m = plane.z_centre_m;
        site.cost = candidate.cost;
        site.slope_deg = plane.IncidenceRad() * kDegPerRad;
        site.roughness_m = worst;
        site.rms_roughness_m = plane.rms_m;
        site.margin_m =
            HazardMargin(grid, plane, r, c, radius_m, platform.max_roughness_m, site.margin_to);
        site.clearance_m = clearance_m[grid.Index(r, c)];
        return site;
    }

    LandingSite none;
    const std::string rotor = Format("no site fits the %.2f m rotor: ", platform.rotor_diameter_m);
    if (whole == 0) {
        none.reason = rotor + "no rotor-sized window of the map is free of unknown cells";
    } else if (level == 0) {
        none.reason = rotor + Format("every whole window is steeper than %.1f deg (least %.2f deg)",
                                     platform.max_slope_deg, least_slope * kDegPerRad);
    } else if (candidates.empty()) {
        none.reason = rotor + Format("every level window is rougher than %.3f m RMS (least %.4f m)",
                                     platform.max_roughness_m, least_rms);
    } else {
        none.reason =
            rotor +
            Format(
                "every candidate disc has a cell more than %.3f m off its plane (least worst "
                "%.4f m)",
                platform.max_roughness_m, least_disc_residual);
        if (!std::isfinite(least_disc_residual)) {
            none.reason =
                rotor + Format("every candidate disc has a cell more than %.3f m off its plane",
                               platform.max_roughness_m);
        }
    }
    return none;
}

}  // namespace sistr::landing
