#include "mapping_checks.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sistr/core/error.hpp"
#include "sistr/core/statistics.hpp"

namespace sistr::mapping {
namespace {

std::string ScanName(std::size_t s, const std::vector<double>& t) {
    char text[96];
    std::snprintf(text, sizeof text, "scan %zu (t = %.6g s)", s, s < t.size() ? t[s] : 0.0);
    return text;
}

void RequirePositive(double value, const char* field) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        throw Error(std::string("mapping configuration: ") + field + " = " + std::to_string(value) +
                    ", expected a finite number > 0");
    }
}

// Runs of consecutive flagged scans, as "scans a-b (t x-y s)".
std::vector<std::string> Runs(const std::vector<bool>& flagged, const std::vector<double>& t) {
    std::vector<std::string> runs;
    for (std::size_t s = 0; s < flagged.size();) {
        if (!flagged[s]) {
            ++s;
            continue;
        }
        std::size_t e = s;
        while (e + 1 < flagged.size() && flagged[e + 1]) ++e;
        char text[128];
        std::snprintf(text, sizeof text, "scans %zu-%zu (t %.3f-%.3f s)", s, e, t[s], t[e]);
        runs.push_back(text);
        s = e + 1;
    }
    return runs;
}

std::string Joined(const std::vector<std::string>& runs, std::size_t limit) {
    std::string text;
    for (std::size_t k = 0; k < runs.size() && k < limit; ++k) text += (k ? ", " : "") + runs[k];
    if (runs.size() > limit) text += ", ... (" + std::to_string(runs.size()) + " stretches)";
    return text;
}

}  // namespace

void CheckMappingInput(const MappingInput& input, const MappingConfig& config) {
    const std::size_t n = input.t.size();
    if (n < 2) throw Error("mapping needs at least 2 scans, got " + std::to_string(n));
    if (input.measured.size() != n || input.points_s.size() != n) {
        throw Error("mapping input: " + std::to_string(n) + " scan times, " +
                    std::to_string(input.measured.size()) + " measured poses, " +
                    std::to_string(input.points_s.size()) +
                    " scans of points: expected equal counts");
    }
    for (std::size_t s = 0; s < n; ++s) {
        if (!std::isfinite(input.t[s]) || (s > 0 && !(input.t[s] > input.t[s - 1]))) {
            throw Error("mapping input: " + ScanName(s, input.t) +
                        ": time not finite or not after the previous scan's");
        }
        for (int k = 0; k < 6; ++k) {
            if (!std::isfinite(input.measured[s].values[k])) {
                static const char* kNames[] = {"x", "y", "z", "roll", "pitch", "yaw"};
                throw Error("mapping input: " + ScanName(s, input.t) + ": measured pose " +
                            kNames[k] + " is " + std::to_string(input.measured[s].values[k]) +
                            ", expected a finite number");
            }
        }
        for (const Eigen::Vector2d& p : input.points_s[s]) {
            if (!p.allFinite())
                throw Error("mapping input: " + ScanName(s, input.t) + ": a return is not finite");
        }
    }
    for (double v : input.mount.values) {
        if (!std::isfinite(v)) throw Error("mapping input: the mount pose is not finite");
    }
    RequirePositive(config.prior_sd_m, "prior_sd_m");
    RequirePositive(config.prior_sd_rad, "prior_sd_rad");
    RequirePositive(config.differential_sd_m, "differential_sd_m");
    RequirePositive(config.differential_sd_rad, "differential_sd_rad");
    RequirePositive(config.point_sd_m, "point_sd_m");
    RequirePositive(config.alpha, "alpha");
    RequirePositive(config.nll_tolerance, "nll_tolerance");
    if (config.links == MappingLinks::kConsistent) {
        RequirePositive(config.link_min_gap_s, "link_min_gap_s");
        RequirePositive(config.link_cell_m, "link_cell_m");
        RequirePositive(config.link_min_overlap, "link_min_overlap");
        RequirePositive(config.link_max_distance_m, "link_max_distance_m");
        RequirePositive(config.link_max_off_plane_m, "link_max_off_plane_m");
        RequirePositive(config.link_loss_chi2, "link_loss_chi2");
        RequirePositive(config.link_search_sd_m, "link_search_sd_m");
        RequirePositive(config.link_search_sd_rad, "link_search_sd_rad");
        if (config.link_close_iterations < 0 || config.heading_span_scans < 0 ||
            !(config.link_nll_tolerance >= 0.0) ||
            !(config.link_min_fit >= 0.0 && config.link_min_fit <= 1.0) ||
            !(config.link_seed_fit >= 0.0 && config.link_seed_fit <= 1.0)) {
            throw Error(
                "mapping configuration: link_close_iterations, heading_span_scans and "
                "link_nll_tolerance must be >= 0, link_min_fit and link_seed_fit in [0, 1]");
        }
        if (config.link_every < 1 || config.links_per_scan < 1 || config.link_min_overlap > 1.0 ||
            !(config.link_min_inliers >= 0.0 && config.link_min_inliers <= 1.0)) {
            throw Error(
                "mapping configuration: link_every and links_per_scan must be >= 1, "
                "link_min_overlap in (0, 1] and link_min_inliers in [0, 1]");
        }
    }
    if (!(config.patch_root_m >= 0.0)) {
        throw Error("mapping configuration: patch_root_m is " +
                    std::to_string(config.patch_root_m) +
                    ", expected >= 0 (0: no surface patches)");
    }
    if (config.patch_root_m > 0.0) {
        RequirePositive(config.patch_least_m, "patch_least_m");
        RequirePositive(config.patch_planar_rms_m, "patch_planar_rms_m");
        RequirePositive(config.patch_planar_max_m, "patch_planar_max_m");
        RequirePositive(config.patch_point_sd_m, "patch_point_sd_m");
        if (!(config.patch_min_span_s >= 0.0) || !(config.patch_merge_angle_rad >= 0.0) ||
            config.patch_rounds < 1) {
            throw Error(
                "mapping configuration: patch_min_span_s and patch_merge_angle_rad must be >= 0, "
                "patch_rounds >= 1");
        }
    }
    if (config.point_stride < 1 || config.max_iterations < 1 || config.solver_iterations < 1 ||
        config.min_points < 1) {
        throw Error(
            "mapping configuration: point_stride, max_iterations, solver_iterations and "
            "min_points must be >= 1");
    }
    const bool any = std::any_of(
        input.points_s.begin(), input.points_s.end(),
        [&](const auto& points) { return static_cast<int>(points.size()) >= config.min_points; });
    if (!any) {
        throw Error("mapping input: none of the " + std::to_string(n) + " scans has " +
                    std::to_string(config.min_points) +
                    " or more returns (all beams no-return?): nothing to align");
    }
}

double TangentSpread(const std::vector<Eigen::Vector2d>& points_s) {
    // Tangents over a baseline of at least 0.2 m, so that range noise does not turn them; returns
    // farther than 1 m apart are on different surfaces.
    constexpr double kMinBaselineM = 0.2;
    constexpr double kMaxBaselineM = 1.0;
    Eigen::Matrix2d tensor = Eigen::Matrix2d::Zero();
    int tangents = 0;
    std::size_t j = 0;
    for (std::size_t k = 0; k < points_s.size(); ++k) {
        j = std::max(j, k + 1);
        while (j < points_s.size() && (points_s[j] - points_s[k]).norm() < kMinBaselineM) ++j;
        if (j >= points_s.size()) break;
        const Eigen::Vector2d d = points_s[j] - points_s[k];
        const double length = d.norm();
        if (length > kMaxBaselineM) continue;
        tensor += (d / length) * (d / length).transpose();
        ++tangents;
    }
    if (tangents < 3) return 1.0;
    const Eigen::Vector2d eigen =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(tensor).eigenvalues();
    return eigen.maxCoeff() > 0.0 ? eigen.minCoeff() / eigen.maxCoeff() : 1.0;
}

std::vector<std::string> ScanWarnings(const MappingInput& input, const MappingConfig& config) {
    const std::size_t n = input.t.size();
    std::vector<bool> empty(n), featureless(n);
    std::size_t empty_count = 0, featureless_count = 0;
    for (std::size_t s = 0; s < n; ++s) {
        empty[s] = static_cast<int>(input.points_s[s].size()) < config.min_points;
        featureless[s] = !empty[s] && TangentSpread(input.points_s[s]) < config.degenerate_ratio;
        empty_count += empty[s];
        featureless_count += featureless[s];
    }
    std::vector<std::string> warnings;
    if (empty_count > 0) {
        warnings.push_back(
            std::to_string(empty_count) + " of " + std::to_string(n) + " scans have fewer than " +
            std::to_string(config.min_points) +
            " returns and get no scan-consistency term (eq. 3); their poses rest on the "
            "pose measurements: " +
            Joined(Runs(empty, input.t), 5));
    }
    if (featureless_count > 0) {
        warnings.push_back(
            std::to_string(featureless_count) + " of " + std::to_string(n) +
            " scans are featureless (their returns lie along one line, as in a straight "
            "corridor): motion along that line rests on the pose measurements: " +
            Joined(Runs(featureless, input.t), 5));
    }
    std::vector<double> steps;
    for (std::size_t s = 1; s < n; ++s) steps.push_back(input.t[s] - input.t[s - 1]);
    const double median = Median(steps);
    std::vector<bool> gap(n, false);
    std::size_t gaps = 0;
    for (std::size_t s = 1; s < n; ++s) {
        gap[s] = steps[s - 1] > 10.0 * median;
        gaps += gap[s];
    }
    if (gaps > 0) {
        std::string where;
        for (std::size_t s = 1, listed = 0; s < n && listed < 5; ++s) {
            if (!gap[s]) continue;
            char text[96];
            std::snprintf(text, sizeof text, "%s%.3f-%.3f s", listed ? ", " : "", input.t[s - 1],
                          input.t[s]);
            where += text;
            ++listed;
        }
        char text[160];
        std::snprintf(text, sizeof text,
                      "%zu gaps between scans longer than 10 median scan periods (%.4g s): ", gaps,
                      median);
        warnings.push_back(text + where +
                           "; the scans either side are still aligned to each other (eq. 3)");
    }
    return warnings;
}

void CheckFinitePoses(const double* poses, std::size_t scans, const std::vector<double>& t) {
    for (std::size_t s = 0; s < scans; ++s) {
        for (int k = 0; k < 6; ++k) {
            if (!std::isfinite(poses[6 * s + k])) {
                throw Error("mapping: the optimiser returned a non-finite pose for " +
                            ScanName(s, t) + "; the input or configuration is degenerate");
            }
        }
    }
}

std::vector<std::string> LinkWarnings(const std::vector<ScanLink>& links,
                                      const std::vector<double>& t, const MappingConfig& config) {
    std::vector<std::string> warnings;
    if (config.links != MappingLinks::kConsistent) return warnings;
    if (links.empty()) {
        char text[256];
        std::snprintf(
            text, sizeof text,
            "no scan returns to an area seen %.3g s or more before it (no overlap between "
            "passes): the map holds together only through consecutive scans, as the "
            "paper's eq. 3",
            config.link_min_gap_s);
        warnings.push_back(text);
        return warnings;
    }
    std::vector<std::string> rejected;
    for (const ScanLink& link : links) {
        if (!link.rejected) continue;
        char text[96];
        std::snprintf(text, sizeof text, " (%zu of %zu inliers)", link.inliers, link.associated);
        rejected.push_back(ScanName(link.a, t) + " - " + ScanName(link.b, t) + text);
    }
    if (rejected.empty()) return warnings;
    std::string text = std::to_string(rejected.size()) + " of " + std::to_string(links.size()) +
                       " links between non-consecutive scans disagree with the solution and were "
                       "left out: ";
    constexpr std::size_t kNamed = 10;
    for (std::size_t k = 0; k < std::min(rejected.size(), kNamed); ++k)
        text += (k ? "; " : "") + rejected[k];
    if (rejected.size() > kNamed)
        text += "; and " + std::to_string(rejected.size() - kNamed) + " more";
    warnings.push_back(text);
    return warnings;
}

}  // namespace sistr::mapping
