// ScanGeometry::IncidenceDeg (scan_geometry.hpp): spec 6.1's incidence_deg. The caster gives
// ranges, not normals, so the surface's normal comes from four rays around each beam: two along
// the scan (the beam's angle +-kOffsetRad) and two across it (out of the scan plane by as much),
// whose hits span the surface's tangent plane. Each offset set is one fan per scan.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "scan_geometry.hpp"

namespace sistr::diagnose {
namespace {

// 1 mrad: 8 mm apart at the LMS200's reach, inside any face of the scenes' boxes and posts.
constexpr double kOffsetRad = 1e-3;
// A range's second difference over the four rays beyond this is an edge or a corner, not a plane
// (a plane's is r * offset^2 * (1 + 2 tan^2): under a millimetre short of grazing).
constexpr double kPlanarM = 0.01;

}  // namespace

void ScanGeometry::IncidenceDeg(const GeometryParams& params, std::uint32_t scan, int beam0,
                                int beam1, std::vector<float>& out) const {
    out.assign(static_cast<std::size_t>(beams_), std::numeric_limits<float>::quiet_NaN());
    beam0 = std::max(beam0, 0);
    beam1 = std::min(beam1, beams_ - 1);
    if (beam1 < beam0) return;
    // Only the beams asked for are cast: a fan's beams are consecutive from its first angle.
    const auto first_beam = static_cast<std::size_t>(beam0);
    const auto beams = static_cast<std::size_t>(beam1 - beam0 + 1);
    const Eigen::Isometry3d mount = sensor_.mount.Transform();
    Eigen::Isometry3d T_cs = mount;
    T_cs.linear() = mount.linear() * RotationFromRpy(params.roll, params.pitch, params.yaw);
    const Eigen::Isometry3d T_ws = CarriageAt(scan, params.latency_s).Transform() * T_cs;
    const double first = sensor_.BeamAngleDeg(0) * M_PI / 180.0,
                 step = sensor_.res_deg * M_PI / 180.0;
    // Centre, along the scan -/+, across it -/+: (angle offset, elevation).
    constexpr std::array<std::array<double, 2>, 5> kOffsets = {
        {{0, 0}, {-kOffsetRad, 0}, {kOffsetRad, 0}, {0, -kOffsetRad}, {0, kOffsetRad}}};
    std::array<std::vector<sensor::SurfaceHit>, 5> hits;
    std::array<std::vector<Eigen::Vector3d>, 5> dirs;
    std::mt19937_64 unused(1);  // solids only: the caster draws nothing
    for (std::size_t k = 0; k < kOffsets.size(); ++k) {
        const double a = kOffsets[k][0], e = kOffsets[k][1];
        dirs[k].resize(beams);
        hits[k].resize(beams);
        for (std::size_t b = 0; b < beams; ++b) {
            const double phi = first + static_cast<double>(first_beam + b) * step + a;
            dirs[k][b] = T_ws.linear() * Eigen::Vector3d(std::sin(phi) * std::cos(e),
                                                         -std::cos(phi) * std::cos(e), std::sin(e));
        }
        const sensor::BeamFan fan{T_ws.translation(),
                                  T_ws.linear(),
                                  first + static_cast<double>(first_beam) * step + a,
                                  step,
                                  dirs[k],
                                  std::abs(e)};
        caster_.CastFan(fan, reach_m_, unused, hits[k]);
    }
    for (std::size_t b = 0; b < beams; ++b) {
        std::array<double, 5> r{};
        bool all = true;
        for (std::size_t k = 0; k < 5; ++k) {
            r[k] = hits[k][b].range_m;
            all = all && std::isfinite(r[k]) && r[k] <= reach_m_;
        }
        if (!all || std::abs(r[1] + r[2] - 2 * r[0]) > kPlanarM ||
            std::abs(r[3] + r[4] - 2 * r[0]) > kPlanarM)
            continue;
        const auto point = [&](std::size_t k) { return Eigen::Vector3d(r[k] * dirs[k][b]); };
        const Eigen::Vector3d normal = (point(2) - point(1)).cross(point(4) - point(3));
        if (normal.norm() == 0.0) continue;
        const double cosine = std::abs(normal.normalized().dot(dirs[0][b]));
        out[first_beam + b] = static_cast<float>(std::acos(std::min(1.0, cosine)) * 180.0 / M_PI);
    }
}

}  // namespace sistr::diagnose
