// sistr_bench_landing: the full-resolution landing-zone cost map (a plane fitted to a window at
// every cell, eqs. 10-13, plus the cost maps) of a 1024 x 1024 grid, a 2 m rotor at 1 cm cells
// (a 201 x 201-cell window), on one core, against the 100 ms goal: the first call of the
// process, as a user's run makes it (every buffer fresh), and a warm call reusing the buffers,
// with what fresh memory costs on the machine at the time; then the naive per-window fit (each
// window's moments summed cell by cell) on a measured random subset of windows, extrapolated to
// all of them, with the ratio (goal >= 100x).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sistr/landing/huge_page_buffer.hpp"
#include "sistr/landing/landing_plane_fit.hpp"
#include "sistr/landing/landing_zone.hpp"

namespace {

constexpr int kCells = 1024;
constexpr double kCellM = 0.01;
constexpr double kRotorM = 2.0;
constexpr int kNaiveWindows = 1500;
constexpr int kRepeats = 5;
constexpr double kGoalS = 0.1;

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

// The buffers the cost map allocates: the planes and the seven per-cell maps.
double FreshBytes(const sistr::landing::LandingZone& zone) {
    const auto& p = zone.planes;
    const auto& c = zone.costs;
    return double(p.planes.capacity() * sizeof(p.planes[0])) +
           8.0 * double(p.incidence_rad.capacity() + p.smoothed_z_m.capacity() +
                        p.roughness_m.capacity() + c.slope.capacity() + c.roughness.capacity() +
                        c.total.capacity() + c.site.capacity());
}

// Seconds to touch `mb` MB of fresh memory allocated as the cost maps' buffers are: what fresh
// pages cost on this machine just now. On a virtual machine that depends on whether the host
// still backs the memory the guest hands out (after an idle spell it has often taken it back),
// not on the program: the first call's excess over a warm one follows it.
double FreshMemoryS(std::size_t mb) {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t bytes = mb << 20;
    auto* data = static_cast<volatile char*>(sistr::landing::AllocateOnHugePages(bytes));
    for (std::size_t i = 0; i < bytes; i += 4096) data[i] = 1;
    const double s = Since(start);
    sistr::landing::FreeOnHugePages(const_cast<char*>(data));
    return s;
}

}  // namespace

int main() {
    using namespace sistr::landing;
    const ElevationGrid grid = Terrain();
    LandingZoneConfig config;
    config.cell_m = kCellM;
    config.platform.rotor_diameter_m = kRotorM;
    const int h = RotorHalfWindowCells(kRotorM, kCellM);

    // The call a user's run makes (`sistr lz`: FindLandingZone builds the grid and moves it in):
    // the first of the process, every buffer fresh.
    ElevationGrid input = grid;
    auto start = std::chrono::steady_clock::now();
    LandingZone zone = ComputeLandingCostMap(std::move(input), config);
    const double first_s = Since(start);

    // Warm calls on a grid of the same size reuse the buffers, as a map refitted while it grows
    // does; best of a few, the machine is shared.
    double best_s = INFINITY;
    for (int i = 0; i < kRepeats; ++i) {
        start = std::chrono::steady_clock::now();
        UpdateLandingCostMap(grid, config, zone);
        best_s = std::min(best_s, Since(start));
    }
    // After the first call, so that it cannot leave the first call warm pages.
    const double fresh_100mb_s = FreshMemoryS(100);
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

    // The whole of FindLandingZoneOnGrid (the cost map again, then the site), for scale: site
    // selection depends on the terrain and has no goal.
    ElevationGrid again = grid;
    start = std::chrono::steady_clock::now();
    const LandingZone found = FindLandingZoneOnGrid(std::move(again), config);
    const double find_s = Since(start);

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
        "at every cell (%zu whole), goal < %.0f ms:\n",
        kCells, kCells, kCellM * 100, kRotorM, 2 * h + 1, 2 * h + 1, whole, kGoalS * 1e3);
    std::printf(
        "  first call (the call a user's run makes, every buffer fresh): %.1f ms, %.2f x the "
        "goal\n",
        first_s * 1e3, first_s / kGoalS);
    std::printf("  warm call (buffers reused, best of %d): %.1f ms, %.2f x the goal\n", kRepeats,
                best_s * 1e3, best_s / kGoalS);
    std::printf(
        "  fresh memory on this machine now: %.1f ms per 100 MB; the first call allocates %.0f MB "
        "and took %.1f ms more than a warm one\n",
        fresh_100mb_s * 1e3, FreshBytes(zone) / 1e6, (first_s - best_s) * 1e3);
    std::printf(
        "naive per-window fit: %.1f us per window over %d random windows, extrapolated to %.0f "
        "windows: "
        "%.1f s (checksum %.3g)\n",
        naive_per_window_s * 1e6, kNaiveWindows, windows, naive_s, checksum);
    std::printf("ratio naive / running window sums: %.0fx (goal >= 100x)\n", naive_s / best_s);
    std::printf(
        "at the paper's stride of 1/8 rotor (planes every %d cells, maps still per cell): %.1f "
        "ms\n",
        strided_zone.planes.stride_cells, strided_s * 1e3);
    std::printf(
        "cost map and site together (FindLandingZoneOnGrid, fresh buffers): %.1f ms, site %s at "
        "(%.2f, %.2f) m, margin %.2f m\n",
        find_s * 1e3, found.site.found ? "found" : "not found", found.site.x_m, found.site.y_m,
        found.site.margin_m);
    return first_s < kGoalS && best_s < kGoalS && naive_s / best_s >= 100.0 ? 0 : 1;
}
