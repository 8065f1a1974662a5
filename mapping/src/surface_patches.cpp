#include "surface_patches.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sistr::mapping {

namespace {

// A patch's returns in W as moments, to test a union of patches for planarity.
struct PlaneMoments {
    double count = 0.0;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();

    void Add(const PlaneMoments& other) {
        count += other.count;
        sum += other.sum;
        outer += other.outer;
    }
    Eigen::Vector3d Mean() const { return sum / count; }
    // The plane's normal, offset and the points' rms distance from it.
    void Fit(Eigen::Vector3d& normal, double& offset, double& rms) const {
        const Eigen::Vector3d mean = Mean();
        const Eigen::Matrix3d covariance = outer / count - mean * mean.transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
        normal = eigen.eigenvectors().col(0);
        offset = normal.dot(mean);
        rms = std::sqrt(std::max(eigen.eigenvalues()[0], 0.0));
    }
};

struct MapPoint {
    Eigen::Vector3d p_w;
    std::size_t scan;
    std::size_t index;
};

class PatchFinder {
  public:
    PatchFinder(const std::vector<std::vector<Eigen::Vector3d>>& points_c,
                const std::vector<double>& t, const SurfacePatchSettings& settings)
        : points_c_(points_c), t_(t), settings_(settings) {}

    // The voxel of edge `size` holding `members` (indices into points): a patch if planar,
    // else its eight halves.
    void Visit(const std::vector<MapPoint>& points, std::vector<std::size_t>& members,
               const Eigen::Vector3d& corner, double size) {
        if (members.size() < static_cast<std::size_t>(2 * settings_.min_scan_points)) return;
        double t_first = t_[points[members.front()].scan], t_last = t_first;
        Eigen::Vector3d mean = Eigen::Vector3d::Zero();
        for (std::size_t m : members) {
            mean += points[m].p_w;
            t_first = std::min(t_first, t_[points[m].scan]);
            t_last = std::max(t_last, t_[points[m].scan]);
        }
        // Seen over too short a time: neither it nor a part of it is worth a landmark.
        if (t_last - t_first < settings_.min_span_s) return;
        mean /= static_cast<double>(members.size());
        Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
        for (std::size_t m : members) {
            const Eigen::Vector3d d = points[m].p_w - mean;
            covariance += d * d.transpose();
        }
        covariance /= static_cast<double>(members.size());
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
        const Eigen::Vector3d normal = eigen.eigenvectors().col(0);
        const double rms = std::sqrt(std::max(eigen.eigenvalues()[0], 0.0));
        // A line of returns (one scan's, or passes along one line) fixes no plane.
        const bool spread =
            eigen.eigenvalues()[1] > 4.0 * settings_.planar_rms_m * settings_.planar_rms_m;
        if (rms <= settings_.planar_rms_m && spread) {
            std::size_t far = 0;
            for (std::size_t m : members) {
                far += std::abs(normal.dot(points[m].p_w - mean)) > settings_.planar_max_m;
            }
            if (static_cast<double>(far) <=
                settings_.planar_outlier_share * static_cast<double>(members.size())) {
                AddPatch(points, members, normal, normal.dot(mean), rms, size);
                return;
            }
        }
        const double half = 0.5 * size;
        if (half < settings_.least_m) return;
        std::array<std::vector<std::size_t>, 8> children;
        for (std::size_t m : members) {
            const Eigen::Vector3d local = points[m].p_w - corner;
            const int child = (local.x() >= half ? 1 : 0) | (local.y() >= half ? 2 : 0) |
                              (local.z() >= half ? 4 : 0);
            children[child].push_back(m);
        }
        members.clear();
        members.shrink_to_fit();
        for (int child = 0; child < 8; ++child) {
            const Eigen::Vector3d offset((child & 1) ? half : 0.0, (child & 2) ? half : 0.0,
                                         (child & 4) ? half : 0.0);
            Visit(points, children[child], corner + offset, half);
        }
    }

    std::vector<SurfacePatch> TakePatches() { return std::move(patches_); }
    std::vector<PlaneMoments> TakeMoments() { return std::move(moments_); }

  private:
    void AddPatch(const std::vector<MapPoint>& points, const std::vector<std::size_t>& members,
                  const Eigen::Vector3d& normal, double offset, double rms, double size) {
        SurfacePatch patch;
        patch.normal = normal;
        patch.offset = offset;
        patch.rms_m = rms;
        patch.size_m = size;
        // members are in scan order (the points were laid out scan by scan).
        for (std::size_t begin = 0; begin < members.size();) {
            const std::size_t scan = points[members[begin]].scan;
            std::size_t end = begin;
            while (end < members.size() && points[members[end]].scan == scan) ++end;
            const std::size_t count = end - begin;
            if (count >= static_cast<std::size_t>(settings_.min_scan_points)) {
                PatchObservation observation;
                observation.scan = scan;
                observation.points = static_cast<double>(count);
                Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
                for (std::size_t k = begin; k < end; ++k)
                    centroid += points_c_[scan][points[members[k]].index];
                centroid /= observation.points;
                Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
                for (std::size_t k = begin; k < end; ++k) {
                    const Eigen::Vector3d d = points_c_[scan][points[members[k]].index] - centroid;
                    covariance += d * d.transpose();
                }
                covariance /= observation.points;
                const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
                observation.centroid_c = centroid;
                for (int k = 0; k < 3; ++k) {
                    observation.variances[k] = std::max(eigen.eigenvalues()[k], 0.0);
                    observation.axes[k] = eigen.eigenvectors().col(k);
                }
                patch.observations.push_back(observation);
            }
            begin = end;
        }
        if (patch.observations.size() < 2) return;
        PlaneMoments moments;
        for (std::size_t m : members) {
            moments.count += 1.0;
            moments.sum += points[m].p_w;
            moments.outer += points[m].p_w * points[m].p_w.transpose();
        }
        patches_.push_back(std::move(patch));
        moments_.push_back(moments);
    }

    const std::vector<std::vector<Eigen::Vector3d>>& points_c_;
    const std::vector<double>& t_;
    const SurfacePatchSettings& settings_;
    std::vector<SurfacePatch> patches_;
    std::vector<PlaneMoments> moments_;
};

// Greedy, largest first: each patch joins the first group whose plane it shares (normals within
// the angle, the union still within planar_rms_m of one plane, the patch's centroid within it).
std::vector<SurfacePatch> MergeCoplanar(std::vector<SurfacePatch> patches,
                                        std::vector<PlaneMoments> moments,
                                        const SurfacePatchSettings& settings) {
    std::vector<std::size_t> order(patches.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return moments[a].count > moments[b].count;
    });
    const double cos_angle = std::cos(settings.merge_angle_rad);
    std::vector<SurfacePatch> groups;
    std::vector<PlaneMoments> group_moments;
    for (std::size_t k : order) {
        bool joined = false;
        for (std::size_t g = 0; g < groups.size() && !joined; ++g) {
            if (std::abs(groups[g].normal.dot(patches[k].normal)) < cos_angle) continue;
            if (std::abs(groups[g].normal.dot(moments[k].Mean()) - groups[g].offset) >
                settings.planar_rms_m)
                continue;
            PlaneMoments united = group_moments[g];
            united.Add(moments[k]);
            Eigen::Vector3d normal;
            double offset = 0.0, rms = 0.0;
            united.Fit(normal, offset, rms);
            if (rms > settings.planar_rms_m) continue;
            group_moments[g] = united;
            groups[g].normal = normal;
            groups[g].offset = offset;
            groups[g].rms_m = rms;
            groups[g].size_m = std::max(groups[g].size_m, patches[k].size_m);
            groups[g].voxels += patches[k].voxels;
            for (PatchObservation& o : patches[k].observations) groups[g].observations.push_back(o);
            joined = true;
        }
        if (!joined) {
            groups.push_back(std::move(patches[k]));
            group_moments.push_back(moments[k]);
        }
    }
    return groups;
}

}  // namespace

std::vector<SurfacePatch> FindSurfacePatches(
    const std::vector<std::vector<Eigen::Vector3d>>& points_c, const std::vector<double>& t,
    const std::vector<Pose>& poses, const SurfacePatchSettings& settings) {
    std::vector<MapPoint> points;
    std::size_t total = 0;
    for (const auto& scan : points_c) total += scan.size();
    points.reserve(total);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    for (std::size_t s = 0; s < points_c.size(); ++s) {
        const Eigen::Matrix3d R = poses[s].Rotation();
        const Eigen::Vector3d translation = poses[s].Translation();
        for (std::size_t i = 0; i < points_c[s].size(); ++i) {
            points.push_back({R * points_c[s][i] + translation, s, i});
            lo = lo.cwiseMin(points.back().p_w);
        }
    }
    if (points.empty()) return {};
    // Root voxels on a grid from the map's lowest corner; each keeps its points in scan order.
    struct Keyed {
        std::array<long, 3> key;
        std::size_t point;
    };
    std::vector<Keyed> keyed;
    keyed.reserve(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
        const Eigen::Vector3d cell = ((points[k].p_w - lo) / settings.root_m).array().floor();
        keyed.push_back({{static_cast<long>(cell.x()), static_cast<long>(cell.y()),
                          static_cast<long>(cell.z())},
                         k});
    }
    std::stable_sort(keyed.begin(), keyed.end(),
                     [](const Keyed& a, const Keyed& b) { return a.key < b.key; });
    PatchFinder finder(points_c, t, settings);
    for (std::size_t begin = 0; begin < keyed.size();) {
        std::size_t end = begin;
        std::vector<std::size_t> members;
        while (end < keyed.size() && keyed[end].key == keyed[begin].key)
            members.push_back(keyed[end++].point);
        const Eigen::Vector3d corner =
            lo + settings.root_m * Eigen::Vector3d(static_cast<double>(keyed[begin].key[0]),
                                                   static_cast<double>(keyed[begin].key[1]),
                                                   static_cast<double>(keyed[begin].key[2]));
        finder.Visit(points, members, corner, settings.root_m);
        begin = end;
    }
    if (settings.merge_angle_rad <= 0.0) return finder.TakePatches();
    std::vector<SurfacePatch> patches = finder.TakePatches();
    return MergeCoplanar(std::move(patches), finder.TakeMoments(), settings);
}

}  // namespace sistr::mapping
