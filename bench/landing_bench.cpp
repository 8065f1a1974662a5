// sistr_bench_landing: the full-resolution landing-zone cost map (a plane fitted to a window at
// every cell, eqs. 10-13, plus the cost maps) of a 1024 x 1024 grid, a 2 m rotor at 1 cm cells
// (a 201 x 201-cell window), on one core, against the 100 ms goal; and the naive per-window
// fit (each window's moments summed cell by cell) on a measured random subset of windows,
// extrapolated to all of them, with the ratio (goal >= 100x).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sistr/landing/landing_plane_fit.hpp"
#include "sistr/landing/landing_zone.hpp"

namespace {

constexpr int kCells = 1024;
constexpr double kCellM = 0.01;
constexpr double kRotorM = 2.0;
constexpr int kNaiveWindows = 1500;
constexpr int kRepeats = 5;

double Since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Rolling ground, blocks, noise and a few unseen patches (seeded).
sistr::landing::ElevationGrid Terrain() {
    std::mt19937 rng(2009);
    std::normal_distribution<double> noise(0.0, 0.01);
    std::vector<double> z(static_cast<std::size_t>(kCells) * kCells);
    for (int r = 0; r < kCells; ++r) {
        for (int c = 0; c < kCells; ++c) {
            double h = 0.2 * std::sin(c * 0.004) + 0.1 * std::cos(r * 0.006) + noise(rng);
            if ((r / 128 + c / 128) % 5 == 0 && (r % 128) < 40 && (c % 128) < 50) h += 0.4;
            const bool unseen =
                (r % 300 - 150) * (r % 300 - 150) + (c % 400 - 200) * (c % 400 - 200) < 30 * 30;
            z[static_cast<std::size_t>(r) * kCells + c] = unseen ? NAN : h;
        }
    }
    return sistr::landing::GridFromHeights(kCells, kCells, kCellM, std::move(z));
}

}  // namespace

int main() {
    using namespace sistr::landing;
    const ElevationGrid grid = Terrain();
    LandingZoneConfig config;
    config.cell_m = kCellM;
    config.platform.rotor_diameter_m = kRotorM;
    const int h = RotorHalfWindowCells(kRotorM, kCellM);

    // The first call allocates every buffer (about 200 MB: fresh pages are slow on a shared
    // machine); later calls on a grid of the same size reuse them, as a map refitted while it
    // grows does. Best of a few warm runs: the machine is shared.
    LandingZone zone;
    auto start = std::chrono::steady_clock::now();
    UpdateLandingCostMap(grid, config, zone);
    const double cold_s = Since(start);
    double best_s = INFINITY;
    for (int i = 0; i < kRepeats; ++i) {
        start = std::chrono::steady_clock::now();
        UpdateLandingCostMap(grid, config, zone);
        best_s = std::min(best_s, Since(start));
    }
    const std::size_t whole =
        static_cast<std::size_t>(std::count_if(zone.planes.planes.begin(), zone.planes.planes.end(),
                                               [](const WindowPlane& p) { return p.full; }));

    // The paper's increment of 1/8 rotor diameter between planes (25 cells here).
    LandingZoneConfig strided = config;
    strided.paper_stride = true;
    LandingZone strided_zone;
    UpdateLandingCostMap(grid, strided, strided_zone);
    double strided_s = INFINITY;
    for (int i = 0; i < kRepeats; ++i) {
        start = std::chrono::steady_clock::now();
        UpdateLandingCostMap(grid, strided, strided_zone);
        strided_s = std::min(strided_s, Since(start));
    }

    std::mt19937 rng(7);
    std::uniform_int_distribution<int> cell(0, kCells - 1);
    double checksum = 0.0;
    start = std::chrono::steady_clock::now();
    for (int i = 0; i < kNaiveWindows; ++i) {
        checksum += FitWindowDirect(grid, cell(rng), cell(rng), h).slope_x;
    }
    const double naive_per_window_s = Since(start) / kNaiveWindows;
    const double windows = double(kCells) * kCells;
    const double naive_s = naive_per_window_s * windows;

    std::printf(
        "landing cost map: %d x %d cells of %.0f cm, %.0f m rotor (%d x %d-cell window), a window "
        "at every "
        "cell (%zu whole): %.1f ms (best of %d warm runs; goal < 100 ms), first call %.1f ms with "
        "allocation\n",
        kCells, kCells, kCellM * 100, kRotorM, 2 * h + 1, 2 * h + 1, whole, best_s * 1e3, kRepeats,
        cold_s * 1e3);
    std::printf(
        "naive per-window fit: %.1f us per window over %d random windows, extrapolated to %.0f "
        "windows: "
        "%.1f s (checksum %.3g)\n",
        naive_per_window_s * 1e6, kNaiveWindows, windows, naive_s, checksum);
    std::printf("ratio naive / summed-area: %.0fx (goal >= 100x)\n", naive_s / best_s);
    std::printf(
        "at the paper's stride of 1/8 rotor (planes every %d cells, maps still per cell): %.1f "
        "ms\n",
        strided_zone.planes.stride_cells, strided_s * 1e3);
    return best_s < 0.1 && naive_s / best_s >= 100.0 ? 0 : 1;
}
