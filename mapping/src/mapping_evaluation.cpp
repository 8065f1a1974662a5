#include "sistr/mapping/mapping_evaluation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <numbers>
#include <random>
#include <sstream>
#include <unordered_set>
#include <utility>

#include "sistr/core/error.hpp"
#include "sistr/core/statistics.hpp"

namespace sistr::mapping {
namespace {

double RotationAngle(const Eigen::Matrix3d& R) { return Eigen::AngleAxisd(R).angle(); }

double BoxDistance(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Vector3d& p) {
    const Eigen::Vector3d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    if (outside.squaredNorm() > 0.0) return outside.norm();
    return std::min((p - lo).minCoeff(), (hi - p).minCoeff());  // inside: to the nearest face
}

double CylinderDistance(const recording::SceneCylinder& c, const Eigen::Vector3d& p) {
    const double radial = std::hypot(p.x() - c.base.x(), p.y() - c.base.y()) - c.radius;
    const double axial = std::max(c.base.z() - p.z(), p.z() - (c.base.z() + c.height));
    if (radial > 0.0 || axial > 0.0) return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
    return std::min(-radial, -axial);
}

double WireDistance(const recording::SceneWire& w, const Eigen::Vector3d& p) {
    const Eigen::Vector3d ab = w.b - w.a;
    const double u = std::clamp((p - w.a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return std::abs((p - (w.a + u * ab)).norm() - w.radius);
}

struct MeanSd {
    double mean = 0.0, sd = 0.0;
};
MeanSd Moments(const std::vector<double>& v) {
    MeanSd m;
    if (v.empty()) return m;
    for (double x : v) m.mean += x;
    m.mean /= static_cast<double>(v.size());
    for (double x : v) m.sd += (x - m.mean) * (x - m.mean);
    m.sd = v.size() > 1 ? std::sqrt(m.sd / static_cast<double>(v.size() - 1)) : 0.0;
    return m;
}

}  // namespace

PoseError ComparePoses(const std::vector<Pose>& estimate, const std::vector<Pose>& reference) {
    if (estimate.size() != reference.size() || estimate.empty()) {
        throw Error("pose error: " + std::to_string(estimate.size()) + " estimated and " +
                    std::to_string(reference.size()) + " reference poses, expected equal and > 0");
    }
    PoseError error;
    double sq[3] = {0, 0, 0}, rot = 0.0;
    for (std::size_t s = 0; s < estimate.size(); ++s) {
        const Eigen::Vector3d d = estimate[s].Translation() - reference[s].Translation();
        for (int k = 0; k < 3; ++k) sq[k] += d[k] * d[k];
        const double angle =
            RotationAngle(reference[s].Rotation().transpose() * estimate[s].Rotation());
        rot += angle * angle;
    }
    const double n = static_cast<double>(estimate.size());
    for (int k = 0; k < 3; ++k) error.rms_xyz_m[k] = std::sqrt(sq[k] / n);
    error.rms_translation_m = std::sqrt((sq[0] + sq[1] + sq[2]) / n);
    error.rms_rotation_rad = std::sqrt(rot / n);
    return error;
}

double DistanceToScene(const recording::Scene& scene, const Eigen::Vector3d& p) {
    for (const auto& f : scene.foliage) {
        if ((p.array() >= f.min.array()).all() && (p.array() <= f.max.array()).all()) return 0.0;
    }
    double d = std::abs(p.z() - scene.floor_z);
    for (const auto& b : scene.boxes) d = std::min(d, BoxDistance(b.min, b.max, p));
    for (const auto& c : scene.cylinders) d = std::min(d, CylinderDistance(c, p));
    for (const auto& w : scene.wires) d = std::min(d, WireDistance(w, p));
    return d;
}

MapError CompareToScene(const std::vector<Eigen::Vector3d>& points_w,
                        const recording::Scene& scene) {
    MapError error;
    error.points = points_w.size();
    if (points_w.empty()) return error;
    std::vector<double> d(points_w.size());
    double sum = 0.0, sq = 0.0;
    for (std::size_t k = 0; k < points_w.size(); ++k) {
        d[k] = DistanceToScene(scene, points_w[k]);
        sum += d[k];
        sq += d[k] * d[k];
    }
    const double n = static_cast<double>(d.size());
    error.mean_m = sum / n;
    error.rms_m = std::sqrt(sq / n);
    error.p95_m = NearestRankPercentile(std::move(d), 0.95);
    return error;
}

std::vector<Relation> ReadRelations(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot open the relations file");
    std::vector<Relation> relations;
    std::string line;
    for (std::size_t number = 1; std::getline(in, line); ++number) {
        const auto first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream fields(line);
        double v[8];
        int count = 0;
        while (count < 8 && fields >> v[count]) ++count;
        std::string extra;
        if (count != 8 || (fields >> extra)) {
            throw Error(file.string() + " line " + std::to_string(number) +
                        ": expected 8 numbers 't1 t2 x y z roll pitch yaw'");
        }
        relations.push_back({v[0], v[1], Pose::FromXyzRpy(v[2], v[3], v[4], v[5], v[6], v[7])});
    }
    if (relations.empty()) throw Error(file.string() + ": no relations");
    return relations;
}

std::vector<Relation> RelationsFromPoses(const std::vector<double>& t,
                                         const std::vector<Pose>& reference, double max_dt_s) {
    std::vector<Relation> relations;
    for (std::size_t i = 0; i + 1 < t.size(); ++i) {
        const Eigen::Isometry3d T_inverse = reference[i].Transform().inverse();
        for (std::size_t j = i + 1; j < t.size(); ++j) {
            if (max_dt_s > 0.0 ? t[j] - t[i] > max_dt_s : j > i + 1) break;
            relations.push_back(
                {t[i], t[j], Pose::FromTransform(T_inverse * reference[j].Transform())});
        }
    }
    return relations;
}

std::size_t OccupiedCells(const std::vector<Eigen::Vector3d>& points_w, double cell_m,
                          bool planar) {
    std::vector<std::array<std::int64_t, 3>> cells;
    cells.reserve(points_w.size());
    for (const Eigen::Vector3d& p : points_w) {
        cells.push_back({static_cast<std::int64_t>(std::floor(p.x() / cell_m)),
                         static_cast<std::int64_t>(std::floor(p.y() / cell_m)),
                         planar ? 0 : static_cast<std::int64_t>(std::floor(p.z() / cell_m))});
    }
    std::sort(cells.begin(), cells.end());
    return static_cast<std::size_t>(std::unique(cells.begin(), cells.end()) - cells.begin());
}

std::vector<Relation> SampledRelations(const std::vector<double>& t,
                                       const std::vector<Pose>& reference, double min_dt_s,
                                       double max_dt_s, std::size_t count, std::uint64_t seed) {
    // The pairs by their first scan: for scan i, the j in [first[i], last[i]) qualify.
    const std::size_t n = t.size();
    std::vector<std::size_t> first(n), last(n);
    std::vector<std::uint64_t> before(n + 1, 0);  // pairs of the scans before i
    for (std::size_t i = 0; i < n; ++i) {
        first[i] = static_cast<std::size_t>(
            std::upper_bound(t.begin() + static_cast<std::ptrdiff_t>(i), t.end(), t[i] + min_dt_s) -
            t.begin());
        last[i] = static_cast<std::size_t>(
            std::upper_bound(t.begin() + static_cast<std::ptrdiff_t>(i), t.end(), t[i] + max_dt_s) -
            t.begin());
        before[i + 1] = before[i] + (last[i] > first[i] ? last[i] - first[i] : 0);
    }
    const std::uint64_t total = before[n];
    std::vector<std::uint64_t> picks;
    if (total <= count) {
        picks.resize(total);
        for (std::uint64_t k = 0; k < total; ++k) picks[k] = k;
    } else {
        // Floyd's sampling of `count` distinct pair numbers.
        std::mt19937_64 random(seed);
        std::unordered_set<std::uint64_t> chosen;
        for (std::uint64_t k = total - count; k < total; ++k) {
            const std::uint64_t r = std::uniform_int_distribution<std::uint64_t>(0, k)(random);
            if (!chosen.insert(r).second) chosen.insert(k);
        }
        picks.assign(chosen.begin(), chosen.end());
        std::sort(picks.begin(), picks.end());
    }
    std::vector<Relation> relations;
    relations.reserve(picks.size());
    std::size_t i = 0;
    for (const std::uint64_t k : picks) {
        while (before[i + 1] <= k) ++i;
        const std::size_t j = first[i] + static_cast<std::size_t>(k - before[i]);
        relations.push_back(
            {t[i], t[j],
             Pose::FromTransform(reference[i].Transform().inverse() * reference[j].Transform())});
    }
    return relations;
}

RelationError EvaluateRelations(const std::vector<Relation>& relations,
                                const std::vector<double>& t, const std::vector<Pose>& estimate,
                                double tolerance_s) {
    auto find = [&](double time) {
        const auto it = std::lower_bound(t.begin(), t.end(), time - tolerance_s);
        if (it == t.end() || std::abs(*it - time) > tolerance_s) {
            throw Error("relation time " + std::to_string(time) +
                        " s matches no estimated pose within " + std::to_string(tolerance_s) +
                        " s (do the relations use the log's clock?)");
        }
        return static_cast<std::size_t>(it - t.begin());
    };
    std::vector<double> trans, trans_sq, rot, rot_sq;
    for (const Relation& r : relations) {
        const std::size_t i = find(r.t1), j = find(r.t2);
        const Eigen::Isometry3d estimated =
            estimate[i].Transform().inverse() * estimate[j].Transform();
        const Eigen::Isometry3d error = r.motion.Transform().inverse() * estimated;
        const double e_t = error.translation().norm();
        const double e_r = RotationAngle(error.linear()) * 180.0 / std::numbers::pi;
        trans.push_back(e_t);
        trans_sq.push_back(e_t * e_t);
        rot.push_back(e_r);
        rot_sq.push_back(e_r * e_r);
    }
    RelationError out;
    out.relations = relations.size();
    const MeanSd a = Moments(trans), b = Moments(trans_sq), c = Moments(rot), d = Moments(rot_sq);
    out.abs_trans_mean_m = a.mean;
    out.abs_trans_sd_m = a.sd;
    out.sq_trans_mean_m2 = b.mean;
    out.sq_trans_sd_m2 = b.sd;
    out.abs_rot_mean_deg = c.mean;
    out.abs_rot_sd_deg = c.sd;
    out.sq_rot_mean_deg2 = d.mean;
    out.sq_rot_sd_deg2 = d.sd;
    out.abs_trans_max_m = trans.empty() ? 0.0 : *std::max_element(trans.begin(), trans.end());
    return out;
}

}  // namespace sistr::mapping
