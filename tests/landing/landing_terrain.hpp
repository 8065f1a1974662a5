#pragma once
// Terrains with known answers for the landing-zone tests: a height function sampled as a
// point cloud, one point per cell centre (plus seeded noise), optionally with holes.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace sistr::landing::test {

struct TerrainSampling {
    double x0 = 0.0, y0 = 0.0, x1 = 8.0, y1 = 8.0;  // m
    double spacing_m = 0.05;
    double noise_sd_m = 0.0;
    unsigned seed = 1;
    std::function<bool(double x, double y)> hole;  // no points where true
};

inline std::vector<Eigen::Vector3d> SampleTerrain(const std::function<double(double, double)>& z,
                                                  const TerrainSampling& s) {
    std::mt19937 rng(s.seed);
    std::normal_distribution<double> noise(0.0, s.noise_sd_m > 0 ? s.noise_sd_m : 1.0);
    std::vector<Eigen::Vector3d> points;
    const int nx = static_cast<int>(std::lround((s.x1 - s.x0) / s.spacing_m)) + 1;
    const int ny = static_cast<int>(std::lround((s.y1 - s.y0) / s.spacing_m)) + 1;
    for (int j = 0; j < ny; ++j) {
        for (int i = 0; i < nx; ++i) {
            const double x = s.x0 + i * s.spacing_m, y = s.y0 + j * s.spacing_m;
            if (s.hole && s.hole(x, y)) continue;
            points.emplace_back(x, y, z(x, y) + (s.noise_sd_m > 0 ? noise(rng) : 0.0));
        }
    }
    return points;
}

// Blocks 0.2-0.6 m high on 0.5 m tiles everywhere except a clear square pad of side pad_m
// centred at (cx, cy): the pad is the only place a rotor might fit.
inline std::function<double(double, double)> ClutterWithPad(double cx, double cy, double pad_m,
                                                            unsigned seed = 7) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> height(0.2, 0.6);
    std::vector<double> tiles(64 * 64);
    for (double& h : tiles) h = height(rng);
    return [=](double x, double y) {
        if (std::abs(x - cx) <= 0.5 * pad_m && std::abs(y - cy) <= 0.5 * pad_m) return 0.0;
        const int i = std::clamp(static_cast<int>(std::floor(x / 0.5)), 0, 63);
        const int j = std::clamp(static_cast<int>(std::floor(y / 0.5)), 0, 63);
        return tiles[static_cast<std::size_t>(j * 64 + i)];
    };
}

// A cluttered floor around one clear area a little larger than the rotor: blocks 0.2-0.5 m high
// on every other 0.3 m tile, a solid ring of them 0.6 m wide around the clear area, which is the
// disc of radius_m about (cx, cy) joined with a square bay of half-side bay_half_m centred
// bay_shift_m off (cx, cy) in both x and y. The disc's centre has the most room to the blocks;
// a rotor-sized square window is clear of them only inside the bay, off that centre.
inline std::function<double(double, double)> ClearAreaWithBay(double cx, double cy, double radius_m,
                                                              double bay_shift_m, double bay_half_m,
                                                              unsigned seed = 2) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> height(0.2, 0.5);
    std::vector<double> tiles(40 * 40);
    for (double& h : tiles) h = height(rng);
    return [=](double x, double y) {
        const double dx = x - cx, dy = y - cy, d = std::hypot(dx, dy);
        if (d <= radius_m) return 0.0;
        if (std::abs(dx - bay_shift_m) <= bay_half_m && std::abs(dy - bay_shift_m) <= bay_half_m)
            return 0.0;
        const int i = std::clamp(static_cast<int>(std::floor(x / 0.3)), 0, 39);
        const int j = std::clamp(static_cast<int>(std::floor(y / 0.3)), 0, 39);
        if ((i + j) % 2 != 0 && d > radius_m + 0.6) return 0.0;
        return tiles[static_cast<std::size_t>(j * 40 + i)];
    };
}

inline bool Contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

}  // namespace sistr::landing::test
