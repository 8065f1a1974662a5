#include "hazard_search.hpp"

#include <algorithm>
#include <cmath>

namespace sistr::landing {
namespace {

// floor(sqrt(n)) for n >= 0, exactly.
int IntegerSqrt(long n) {
    long k = static_cast<long>(std::sqrt(double(n)));
    while (k * k > n) --k;
    while ((k + 1) * (k + 1) <= n) ++k;
    return static_cast<int>(k);
}

}  // namespace

SitePlane::SitePlane(const ElevationGrid& grid, const WindowPlane& plane, int r, int c)
    : grid_(grid), r_(r), c_(c), n_(plane.Normal()), d_(-n_.z() * plane.z_centre_m) {}

HazardSearch::HazardSearch(const ElevationGrid& grid, double max_residual_m, double reach_cells)
    : grid_(grid), max_residual_m_(max_residual_m) {
    const int k = static_cast<int>(std::ceil(reach_cells));
    const double reach_squared = reach_cells * reach_cells;
    for (int dr = -k; dr <= k; ++dr) {
        for (int dc = -k; dc <= k; ++dc) {
            const long squared = long(dr) * dr + long(dc) * dc;
            if (double(squared) <= reach_squared) offsets_.push_back({dr, dc, squared});
        }
    }
    std::stable_sort(offsets_.begin(), offsets_.end(),
                     [](const Offset& a, const Offset& b) { return a.squared < b.squared; });
}

std::optional<long> HazardSearch::NearestSquared(const SitePlane& site, long known_clear_squared) {
    const auto beyond =
        std::upper_bound(offsets_.begin(), offsets_.end(), known_clear_squared,
                         [](long squared, const Offset& o) { return squared < o.squared; });
    const auto first = std::find_if(beyond, offsets_.end(), [&](const Offset& o) {
        return IsHazard(site, site.Row() + o.dr, site.Col() + o.dc);
    });
    if (first == offsets_.end()) return std::nullopt;
    // Witnesses from all round the nearest hazard's ring (a band of kBandCells), not just the
    // first: a neighbour's plane differs a little, and a cell that only just broke the limit
    // for this site may not for it.
    const double band = std::sqrt(double(first->squared)) + kBandCells;
    std::vector<std::pair<int, int>>& ring = ring_;
    ring.clear();
    for (auto o = first; o != offsets_.end() && double(o->squared) <= band * band; ++o) {
        const int rr = site.Row() + o->dr, cc = site.Col() + o->dc;
        if (IsHazard(site, rr, cc)) ring.emplace_back(rr, cc);
    }
    const std::size_t step = std::max<std::size_t>(1, ring.size() / kWitnessesPerSearch);
    for (std::size_t i = 0; i < ring.size(); i += step) AddWitness(ring[i].first, ring[i].second);
    return first->squared;
}

bool HazardSearch::WitnessWithin(const SitePlane& site, long max_squared) const {
    auto near_hazard = [&](int rr, int cc) {
        const long dr = rr - site.Row(), dc = cc - site.Col();
        return dr * dr + dc * dc <= max_squared && IsHazard(site, rr, cc);
    };
    for (std::size_t w = 0; w < witness_count_; ++w) {
        if (near_hazard(witnesses_[w].first, witnesses_[w].second)) return true;
    }
    for (std::size_t w = 0; w < witness_count_; ++w) {
        const auto [rr, cc] = witnesses_[w];
        for (int dr = -1; dr <= 1; ++dr) {
            for (int dc = -1; dc <= 1; ++dc) {
                if ((dr != 0 || dc != 0) && near_hazard(rr + dr, cc + dc)) return true;
            }
        }
    }
    return false;
}

bool HazardSearch::HazardWithin(const SitePlane& site, long max_squared) {
    if (max_squared < 0) return false;
    const int k = IntegerSqrt(max_squared);
    // Off the grid within the disc: the edge is a hazard.
    if (site.Row() - k < 0 || site.Row() + k >= grid_.rows || site.Col() - k < 0 ||
        site.Col() + k >= grid_.cols)
        return true;
    // Every step-th row first: a hazard that spans rows (a block, the curve of a slope) shows in
    // a fraction of the reads; then the rows between.
    const int step = std::max(1, k / 8);
    for (int pass = 0; pass < step; ++pass) {
        for (int dr = -k + pass; dr <= k; dr += step) {
            const int w = IntegerSqrt(max_squared - long(dr) * dr);
            const int rr = site.Row() + dr, c0 = site.Col() - w, c1 = site.Col() + w;
            if (!site.AnyOffPlane(rr, c0, c1, max_residual_m_)) continue;
            // Sites of equal bound are tried in row-major order, the next a column to the right:
            // the row's rightmost hazard is the witness nearest it.
            int nearest = c1;
            while (!IsHazard(site, rr, nearest)) --nearest;
            AddWitness(rr, nearest);
            return true;
        }
    }
    return false;
}

void HazardSearch::AddWitness(int r, int c) {
    witnesses_[next_witness_] = {r, c};
    next_witness_ = (next_witness_ + 1) % witnesses_.size();
    witness_count_ = std::min(witness_count_ + 1, witnesses_.size());
}

}  // namespace sistr::landing
