#pragma once
// Synthetic planar scans for the mapper's tests: ranges from a pose (x, y, yaw) to walls given as
// segments, 361 beams over 180 deg, by an independent ray-segment intersection (nothing of the
// sensor's ray casting), with Gaussian range noise. Returns within 30 m only.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace sistr::mapping {

struct Segment {
    Eigen::Vector2d a, b;
};

inline std::vector<Eigen::Vector2d> Scan(const std::vector<Segment>& walls,
                                         const Eigen::Vector3d& pose, std::mt19937_64& rng,
                                         double noise_m) {
    std::normal_distribution<double> noise(0.0, noise_m);
    std::vector<Eigen::Vector2d> points;
    for (int i = 0; i < 361; ++i) {
        const double bearing = -std::numbers::pi / 2 + i * std::numbers::pi / 360.0;
        const Eigen::Vector2d d(std::cos(pose.z() + bearing), std::sin(pose.z() + bearing));
        double best = 1e9;
        for (const Segment& w : walls) {
            const Eigen::Vector2d e = w.b - w.a;
            const double det = d.x() * (-e.y()) - d.y() * (-e.x());
            if (std::abs(det) < 1e-12) continue;
            const Eigen::Vector2d rhs = w.a - pose.head<2>();
            const double t = (rhs.x() * (-e.y()) - rhs.y() * (-e.x())) / det;
            const double u = (d.x() * rhs.y() - d.y() * rhs.x()) / det;
            if (t > 0.05 && u >= 0.0 && u <= 1.0) best = std::min(best, t);
        }
        if (best > 30.0) continue;
        const double r = best + noise(rng);
        points.emplace_back(r * std::cos(bearing), r * std::sin(bearing));
    }
    return points;
}

}  // namespace sistr::mapping
