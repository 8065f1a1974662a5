#include "scan_links.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace sistr::mapping {
namespace {

// Every kSample-th return stands for its scan: the overlap of cells needs no more.
constexpr std::size_t kSample = 4;

struct Footprint {
    std::vector<std::uint64_t> cells;  // sorted, unique
    std::vector<Eigen::Vector3d> sample_w;
    Eigen::Vector3d origin_w = Eigen::Vector3d::Zero();   // the sensor's, W
    Eigen::Vector3d normal_w = Eigen::Vector3d::UnitZ();  // of the scan plane, W
};

std::uint64_t CellKey(const Eigen::Vector3d& p, double cell_m, bool planar) {
    const auto index = [cell_m](double v) {
        return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / cell_m)) +
                                          (1 << 20)) &
               0x1FFFFF;
    };
    return index(p.x()) << 42 | index(p.y()) << 21 | (planar ? 0 : index(p.z()));
}

Footprint FootprintOf(const std::vector<Eigen::Vector3d>& points_c, const Pose& pose,
                      const MountGeometry& mount, const MappingConfig& config) {
    Footprint f;
    const Eigen::Isometry3d T_wc = pose.Transform();
    f.origin_w = T_wc * mount.t_carriage_sensor;
    f.normal_w = T_wc.linear() * mount.R_carriage_sensor.col(2);
    const bool planar = config.dof == MappingDof::kPlanar;
    for (std::size_t i = 0; i < points_c.size(); i += kSample) {
        f.sample_w.push_back(T_wc * points_c[i]);
        f.cells.push_back(CellKey(f.sample_w.back(), config.link_cell_m, planar));
    }
    std::sort(f.cells.begin(), f.cells.end());
    f.cells.erase(std::unique(f.cells.begin(), f.cells.end()), f.cells.end());
    return f;
}

// Mean distance of b's returns from a's scan plane.
double OffPlane(const Footprint& a, const Footprint& b) {
    double sum = 0.0;
    for (const Eigen::Vector3d& p : b.sample_w) sum += std::abs(a.normal_w.dot(p - a.origin_w));
    return b.sample_w.empty() ? 0.0 : sum / static_cast<double>(b.sample_w.size());
}

struct Candidate {
    std::size_t anchor = 0;  // index into the anchors
    double overlap = 0.0;
};

}  // namespace

std::vector<ScanLink> FindScanLinks(const std::vector<std::vector<Eigen::Vector3d>>& points_c,
                                    const std::vector<double>& t, const std::vector<Pose>& poses,
                                    const MountGeometry& mount, const MappingConfig& config) {
    const std::size_t n = points_c.size();
    const bool planar = config.dof == MappingDof::kPlanar;
    std::vector<Footprint> footprints(n);
    std::vector<std::size_t> anchors;  // scans that look for links and may be linked to
    for (std::size_t s = 0; s < n; ++s) {
        if (points_c[s].empty()) continue;
        // A 6-DOF link is refined to the nearest plane among an anchor's neighbours: they need
        // footprints too.
        const bool anchor = s % static_cast<std::size_t>(config.link_every) == 0;
        if (anchor || !planar) footprints[s] = FootprintOf(points_c[s], poses[s], mount, config);
        if (anchor && !footprints[s].cells.empty()) anchors.push_back(s);
    }

    std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> index;  // cell -> anchors
    std::vector<std::uint32_t> shared(anchors.size(), 0);
    std::vector<std::uint32_t> touched;
    std::vector<ScanLink> links;
    std::size_t indexed = 0;
    for (std::size_t k = 0; k < anchors.size(); ++k) {
        const std::size_t b = anchors[k];
        // Earlier anchors at least link_min_gap_s before b enter the index, once.
        while (indexed < k && t[anchors[indexed]] <= t[b] - config.link_min_gap_s) {
            for (const std::uint64_t cell : footprints[anchors[indexed]].cells)
                index[cell].push_back(static_cast<std::uint32_t>(indexed));
            ++indexed;
        }
        if (indexed == 0) continue;
        touched.clear();
        for (const std::uint64_t cell : footprints[b].cells) {
            const auto found = index.find(cell);
            if (found == index.end()) continue;
            for (const std::uint32_t a : found->second) {
                if (shared[a]++ == 0) touched.push_back(a);
            }
        }
        std::sort(touched.begin(), touched.end());
        // Contiguous anchors over the threshold are one visit; each visit's best is kept.
        std::vector<Candidate> visits;
        std::size_t previous = anchors.size();
        for (const std::uint32_t a : touched) {
            const double overlap = static_cast<double>(shared[a]) /
                                   static_cast<double>(std::min(footprints[anchors[a]].cells.size(),
                                                                footprints[b].cells.size()));
            shared[a] = 0;
            if (overlap < config.link_min_overlap) continue;
            if (visits.empty() || a != previous + 1) {
                visits.push_back({a, overlap});
            } else if (overlap > visits.back().overlap) {
                visits.back() = {a, overlap};
            }
            previous = a;
        }
        std::sort(visits.begin(), visits.end(), [](const Candidate& x, const Candidate& y) {
            return x.overlap > y.overlap || (x.overlap == y.overlap && x.anchor < y.anchor);
        });
        std::size_t kept = 0;
        for (const Candidate& visit : visits) {
            if (kept == static_cast<std::size_t>(config.links_per_scan)) break;
            std::size_t a = anchors[visit.anchor];
            if (!planar) {
                // The scan of this visit whose plane b's returns lie nearest to.
                const std::size_t step = static_cast<std::size_t>(config.link_every);
                const std::size_t first = a >= step ? a - step + 1 : 0;
                double best = OffPlane(footprints[a], footprints[b]);
                for (std::size_t c = first; c < std::min(a + step, n); ++c) {
                    if (footprints[c].sample_w.empty() || t[c] > t[b] - config.link_min_gap_s)
                        continue;
                    const double off = OffPlane(footprints[c], footprints[b]);
                    if (off < best) best = off, a = c;
                }
                if (best > config.link_max_off_plane_m) continue;
            }
            links.push_back({a, b, t[b] - t[a], visit.overlap, 0, 0, false});
            ++kept;
        }
    }
    return links;
}

}  // namespace sistr::mapping
