// The plane fits from running window sums against an independent per-window least squares
// (Eigen's QR on the design matrix [x y 1]), and eqs. (10)-(13) against their closed forms.
#include "sistr/landing/landing_plane_fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <cmath>
#include <random>

#include "sistr/core/error.hpp"

namespace sistr::landing {
namespace {

constexpr double kTolerance = 1e-9;

// Rolling terrain, a box and noise, with about 15 % of the cells unknown (seeded).
ElevationGrid RandomGrid(int rows, int cols, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.02);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> z(static_cast<std::size_t>(rows * cols));
    for (int r = 0; r < rows; ++r) {
        for (int c = 0; c < cols; ++c) {
            double h =
                3.0 + 0.3 * std::sin(0.2 * c) + 0.1 * std::cos(0.13 * r) + 0.01 * c + noise(rng);
            if (r > 20 && r < 30 && c > 10 && c < 25) h += 0.5;
            z[static_cast<std::size_t>(r * cols + c)] = u(rng) < 0.15 ? NAN : h;
        }
    }
    return GridFromHeights(rows, cols, 0.04, std::move(z), 12.0, -3.0);
}

struct ReferenceFit {
    bool valid = false;
    double slope_x = 0, slope_y = 0, z_centre = 0, rms = 0;
    int n = 0;
};

ReferenceFit QrFit(const ElevationGrid& grid, int r, int c, int h, double min_fraction) {
    std::vector<Eigen::Vector3d> rows;
    std::vector<double> zs;
    for (int rr = std::max(0, r - h); rr <= std::min(grid.rows - 1, r + h); ++rr)
        for (int cc = std::max(0, c - h); cc <= std::min(grid.cols - 1, c + h); ++cc)
            if (grid.Known(rr, cc)) {
                rows.emplace_back((cc - c) * grid.cell_m, (rr - r) * grid.cell_m, 1.0);
                zs.push_back(grid.At(rr, cc));
            }
    ReferenceFit fit;
    fit.n = static_cast<int>(rows.size());
    if (fit.n < 3 || fit.n < min_fraction * (2 * h + 1) * (2 * h + 1)) return fit;
    Eigen::MatrixXd A(fit.n, 3);
    Eigen::VectorXd b(fit.n);
    for (int i = 0; i < fit.n; ++i)
        A.row(i) = rows[static_cast<std::size_t>(i)].transpose(),
        b(i) = zs[static_cast<std::size_t>(i)];
    const Eigen::Vector3d p = A.colPivHouseholderQr().solve(b);
    fit.valid = true;
    fit.slope_x = p(0), fit.slope_y = p(1), fit.z_centre = p(2);
    fit.rms = std::sqrt((A * p - b).squaredNorm() / fit.n);
    return fit;
}

void ExpectMatchesQr(const ElevationGrid& grid, const PlaneFitMaps& maps,
                     const PlaneFitConfig& config) {
    int compared = 0;
    for (int lr = 0; lr < maps.lattice_rows; ++lr) {
        for (int lc = 0; lc < maps.lattice_cols; ++lc) {
            const int r = lr * config.stride_cells, c = lc * config.stride_cells;
            const WindowPlane& plane =
                maps.planes[static_cast<std::size_t>(lr * maps.lattice_cols + lc)];
            const ReferenceFit ref =
                QrFit(grid, r, c, config.half_window_cells, config.min_known_fraction);
            ASSERT_EQ(plane.valid, ref.valid) << "window at " << r << ", " << c;
            ASSERT_EQ(plane.known_cells, ref.n);
            if (!ref.valid) continue;
            ++compared;
            ASSERT_NEAR(plane.slope_x, ref.slope_x, kTolerance) << r << ", " << c;
            ASSERT_NEAR(plane.slope_y, ref.slope_y, kTolerance) << r << ", " << c;
            ASSERT_NEAR(plane.z_centre_m, ref.z_centre, kTolerance) << r << ", " << c;
            ASSERT_NEAR(plane.rms_m, ref.rms, kTolerance) << r << ", " << c;
        }
    }
    EXPECT_GT(compared, maps.lattice_rows * maps.lattice_cols / 2);
}

TEST(LandingPlaneFit, RunningWindowFitsEqualPerWindowLeastSquaresAtEveryCell) {
    const ElevationGrid grid = RandomGrid(57, 71, 3);
    PlaneFitConfig config;
    config.half_window_cells = 6;
    ExpectMatchesQr(grid, FitPlanes(grid, config), config);
}

TEST(LandingPlaneFit, RunningWindowFitsEqualPerWindowLeastSquaresAtThePapersStride) {
    const ElevationGrid grid = RandomGrid(64, 50, 4);
    PlaneFitConfig config;
    config.half_window_cells = 8;
    config.stride_cells = PaperStrideCells(17 * 0.04, 0.04);
    EXPECT_EQ(config.stride_cells, 2);  // 1/8 of 0.68 m is 0.085 m: two 4 cm cells
    ExpectMatchesQr(grid, FitPlanes(grid, config), config);
}

TEST(LandingPlaneFit, RunningWindowFitsDoNotDriftDownATallGrid) {
    // Each row enters the column sums once and leaves once: 600 rows of rounding, then compared.
    const ElevationGrid grid = RandomGrid(600, 24, 6);
    PlaneFitConfig config;
    config.half_window_cells = 5;
    ExpectMatchesQr(grid, FitPlanes(grid, config), config);
}

TEST(LandingPlaneFit, DirectFitGivesTheSameMapsAsTheRunningWindowFit) {
    const ElevationGrid grid = RandomGrid(40, 45, 5);
    PlaneFitConfig config;
    config.half_window_cells = 5;
    const PlaneFitMaps fast = FitPlanes(grid, config), direct = FitPlanesDirect(grid, config);
    for (std::size_t i = 0; i < grid.z_m.size(); ++i) {
        ASSERT_EQ(std::isnan(fast.roughness_m[i]), std::isnan(direct.roughness_m[i]));
        if (std::isnan(fast.roughness_m[i])) continue;
        ASSERT_NEAR(fast.roughness_m[i], direct.roughness_m[i], kTolerance);
        ASSERT_NEAR(fast.incidence_rad[i], direct.incidence_rad[i], kTolerance);
        ASSERT_NEAR(fast.smoothed_z_m[i], direct.smoothed_z_m[i], kTolerance);
    }
}

TEST(LandingPlaneFit, IncidenceSmoothedHeightAndRoughnessFollowEquationsElevenToThirteen) {
    // A plane z = 1 + 0.2 x - 0.1 y with one cell raised 0.3 m.
    const int n = 21;
    std::vector<double> z(n * n);
    for (int r = 0; r < n; ++r)
        for (int c = 0; c < n; ++c)
            z[static_cast<std::size_t>(r * n + c)] = 1.0 + 0.2 * (c * 0.1) - 0.1 * (r * 0.1);
    const ElevationGrid plane_grid = GridFromHeights(n, n, 0.1, z);
    PlaneFitConfig config;
    config.half_window_cells = 4;
    const PlaneFitMaps maps = FitPlanes(plane_grid, config);
    const double alpha =
        std::acos(1.0 / std::sqrt(1.0 + 0.04 + 0.01));  // n = (-0.2, 0.1, 1) / norm
    const std::size_t centre = plane_grid.Index(10, 10);
    EXPECT_NEAR(maps.incidence_rad[centre], alpha, 1e-12);
    EXPECT_NEAR(maps.smoothed_z_m[centre], 1.0 + 0.2 - 0.1, 1e-12);
    EXPECT_NEAR(maps.roughness_m[centre], 0.0, 1e-12);
    const WindowPlane& p = maps.PlaneAt(10, 10);
    EXPECT_NEAR(p.SmoothedZ(0.3, -0.2), 1.1 + 0.06 + 0.02, 1e-12);

    z[centre] += 0.3;
    const PlaneFitMaps bumped = FitPlanes(GridFromHeights(n, n, 0.1, z), config);
    // The bump lifts its own window's plane by 0.3 / 81 at the centre: |Z - Z_s| = 0.3 (1 - 1/81).
    EXPECT_NEAR(bumped.roughness_m[centre], 0.3 * (1.0 - 1.0 / 81.0), 1e-12);
}

TEST(LandingPlaneFit, RefusesAWindowSmallerThanOneCell) {
    const ElevationGrid grid = RandomGrid(10, 10, 1);
    PlaneFitConfig config;
    config.half_window_cells = 0;
    EXPECT_THROW(FitPlanes(grid, config), Error);
}

}  // namespace
}  // namespace sistr::landing
