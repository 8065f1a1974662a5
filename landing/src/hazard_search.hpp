#pragma once
// Hazards near a candidate site, against the site's own plane: a cell that is unknown, or off
// the plane by more than the platform's roughness limit, or beyond the grid's edge (the hazards
// of LandingSite::margin_m). Three questions, cheapest first: is one of the hazards found at
// earlier sites (witnesses) a hazard here too, within a distance; is there any within a
// distance (the disc read row by row); and the nearest one, cells visited in order of distance
// from the site so that the search stops at the first (O(d^2) cells for a hazard d cells away,
// whatever the grid's size).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <optional>
#include <utility>
#include <vector>

#include "sistr/landing/landing_zone.hpp"

namespace sistr::landing {

// The plane of the window centred on cell (r, c), evaluated at other cells: eq. (12) with the
// normal computed once (WindowPlane::SmoothedZ's arithmetic, so the same values to the bit).
class SitePlane {
  public:
    SitePlane(const ElevationGrid& grid, const WindowPlane& plane, int r, int c);
    // |Z - Z_s| at cell (rr, cc); NaN when the cell is unknown.
    double Residual(int rr, int cc) const {
        const double dx_m = (cc - c_) * grid_.cell_m, dy_m = (rr - r_) * grid_.cell_m;
        return std::abs(grid_.At(rr, cc) - -(n_.x() * dx_m + n_.y() * dy_m + d_) / n_.z());
    }
    // True when a cell of row rr, columns [c0, c1] (inside the grid), is unknown or off the
    // plane by more than max_residual_m: the same arithmetic as Residual, in a loop the
    // compiler vectorises.
    bool AnyOffPlane(int rr, int c0, int c1, double max_residual_m) const {
        const double* z = &grid_.z_m[grid_.Index(rr, 0)];
        const double dy_m = (rr - r_) * grid_.cell_m;
        bool any = false;
        for (int cc = c0; cc <= c1; ++cc) {
            const double dx_m = (cc - c_) * grid_.cell_m;
            any |= !(std::abs(z[cc] - -(n_.x() * dx_m + n_.y() * dy_m + d_) / n_.z()) <=
                     max_residual_m);
        }
        return any;
    }
    int Row() const { return r_; }
    int Col() const { return c_; }

  private:
    const ElevationGrid& grid_;
    int r_, c_;
    Eigen::Vector3d n_;
    double d_;
};

class HazardSearch {
  public:
    // Searches up to reach_cells (> 0) from a site; max_residual_m is the roughness limit.
    HazardSearch(const ElevationGrid& grid, double max_residual_m, double reach_cells);

    // Squared distance in cells from the site to its nearest hazard, or nothing when there is
    // none within the reach; the caller may know there is none within sqrt(known_clear_squared)
    // cells, and the search then starts beyond. Hazards found near the nearest are remembered
    // as witnesses.
    std::optional<long> NearestSquared(const SitePlane& site, long known_clear_squared = -1);

    // True when a hazard lies no more than sqrt(max_squared) cells from the site: the disc read
    // row by row, a whole row at a time (not the nearest; the one found is kept as a witness).
    bool HazardWithin(const SitePlane& site, long max_squared);

    // True when a remembered witness, or a cell next to one, is a hazard for this site no more
    // than sqrt(max_squared) cells from it: neighbouring sites share their obstacles, and where
    // a neighbour's plane moves a hazard's edge it moves it by about a cell, so this settles
    // most "is there a hazard this near?" questions in a few hundred reads.
    bool WitnessWithin(const SitePlane& site, long max_squared) const;

    bool IsHazard(const SitePlane& site, int rr, int cc) const {
        if (rr < 0 || cc < 0 || rr >= grid_.rows || cc >= grid_.cols) return true;
        // NaN (unknown) fails the comparison: a hazard.
        return !(site.Residual(rr, cc) <= max_residual_m_);
    }

  private:
    struct Offset {
        int dr, dc;
        long squared;
    };
    void AddWitness(int r, int c);

    static constexpr double kBandCells = 2.0;
    static constexpr std::size_t kWitnessesPerSearch = 8;

    const ElevationGrid& grid_;
    double max_residual_m_;
    std::vector<Offset> offsets_;  // every offset within the reach, nearest first
    std::array<std::pair<int, int>, 64> witnesses_{};
    std::size_t witness_count_ = 0, next_witness_ = 0;
    std::vector<std::pair<int, int>> ring_;  // the last search's hazards near its nearest
};

}  // namespace sistr::landing
