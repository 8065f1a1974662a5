#include "hazard_clearance.hpp"

#include <algorithm>
#include <cmath>

namespace sistr::landing {
namespace {

// Large but finite, so that the parabola intersections stay defined (the paper's "infinity").
constexpr double kFar = 1e20;

// d[q] = min_p (q - p)^2 + f[p] over one line (the paper's DT(f), section 2.1).
void LowerEnvelope(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                   std::vector<double>& z) {
    const int n = static_cast<int>(f.size());
    int k = 0;
    v[0] = 0;
    z[0] = -INFINITY;
    z[1] = INFINITY;
    auto intersection = [&](int q, int p) {
        return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
    };
    for (int q = 1; q < n; ++q) {
        double s = intersection(q, v[k]);
        while (s <= z[k]) s = intersection(q, v[--k]);  // z[0] = -inf stops it
        ++k;
        v[k] = q;
        z[k] = s;
        z[k + 1] = INFINITY;
    }
    k = 0;
    for (int q = 0; q < n; ++q) {
        while (z[k + 1] < q) ++k;
        d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
    }
}

}  // namespace

std::vector<double> SquaredDistanceToHazard(int rows, int cols,
                                            const std::vector<unsigned char>& hazard) {
    std::vector<double> out(hazard.size());
    for (std::size_t i = 0; i < hazard.size(); ++i) out[i] = hazard[i] ? 0.0 : kFar;
    const int n = std::max(rows, cols);
    std::vector<double> f(static_cast<std::size_t>(n)), d(static_cast<std::size_t>(n)),
        z(static_cast<std::size_t>(n) + 1);
    std::vector<int> v(static_cast<std::size_t>(n));
    f.resize(static_cast<std::size_t>(rows)), d.resize(static_cast<std::size_t>(rows));
    for (int c = 0; c < cols; ++c) {
        for (int r = 0; r < rows; ++r) f[r] = out[static_cast<std::size_t>(r) * cols + c];
        LowerEnvelope(f, d, v, z);
        for (int r = 0; r < rows; ++r) out[static_cast<std::size_t>(r) * cols + c] = d[r];
    }
    f.resize(static_cast<std::size_t>(cols)), d.resize(static_cast<std::size_t>(cols));
    for (int r = 0; r < rows; ++r) {
        std::copy_n(out.begin() + static_cast<std::ptrdiff_t>(r) * cols, cols, f.begin());
        LowerEnvelope(f, d, v, z);
        std::copy_n(d.begin(), cols, out.begin() + static_cast<std::ptrdiff_t>(r) * cols);
    }
    return out;
}

std::vector<double> HazardClearanceM(const ElevationGrid& grid, const PlaneFitMaps& planes,
                                     const LandingPlatform& platform) {
    const double max_slope_rad = platform.max_slope_deg * M_PI / 180.0;
    std::vector<unsigned char> hazard(grid.z_m.size());
    for (std::size_t i = 0; i < hazard.size(); ++i) {
        // NaN roughness (unknown cell, or no plane) fails both comparisons: a hazard.
        hazard[i] = !(planes.roughness_m[i] <= platform.max_roughness_m) ||
                    !(planes.incidence_rad[i] <= max_slope_rad);
    }
    std::vector<double> clearance = SquaredDistanceToHazard(grid.rows, grid.cols, hazard);
    for (int r = 0; r < grid.rows; ++r) {
        for (int c = 0; c < grid.cols; ++c) {
            const double edge =
                std::min({r + 1.0, c + 1.0, double(grid.rows - r), double(grid.cols - c)});
            double& d = clearance[grid.Index(r, c)];
            d = std::min(std::sqrt(d), edge) * grid.cell_m;
        }
    }
    return clearance;
}

}  // namespace sistr::landing
