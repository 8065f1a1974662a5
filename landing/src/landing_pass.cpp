#include "sistr/landing/landing_pass.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "sistr/core/error.hpp"
#include "sistr/recording/recording_metadata.hpp"

namespace sistr::landing {
namespace {

constexpr double kHoverSpanS = 0.25;
constexpr double kHoverMoveM = 0.02;

// Hovering: the sensor moved less than kHoverMoveM between the scans kHoverSpanS before and
// after (a span, so that the encoders' millimetre noise does not read as motion).
std::size_t HoverScan(const std::vector<ProjectedScan>& scans) {
    std::vector<unsigned char> still(scans.size(), 0);
    std::size_t lo = 0, hi = 0;
    for (std::size_t i = 0; i < scans.size(); ++i) {
        while (scans[lo].t < scans[i].t - kHoverSpanS) ++lo;
        while (hi + 1 < scans.size() && scans[hi + 1].t <= scans[i].t + kHoverSpanS) ++hi;
        still[i] = (scans[hi].sensor_w - scans[lo].sensor_w).norm() < kHoverMoveM;
    }
    std::size_t best_first = 0, best_length = 0;
    for (std::size_t i = 0; i < scans.size();) {
        std::size_t j = i;
        while (j < scans.size() && still[j]) ++j;
        if (j - i > best_length) best_length = j - i, best_first = i;
        i = j + 1;
    }
    return best_length == 0 ? scans.size() - 1 : best_first + best_length / 2;
}

}  // namespace

std::size_t LandingPass::FlatScans() const {
    return static_cast<std::size_t>(std::count_if(flatness.begin(), flatness.end(),
                                                  [](const ScanFlatness& f) { return f.flat; }));
}

std::vector<RecordingPointCloud> SplitAtTimes(const RecordingPointCloud& cloud,
                                              const std::vector<double>& times_s) {
    std::vector<double> times = times_s;
    std::sort(times.begin(), times.end());
    std::vector<RecordingPointCloud> passes(times.size() + 1);
    for (RecordingPointCloud& pass : passes)
        pass.angular_resolution_rad = cloud.angular_resolution_rad;
    for (const ProjectedScan& scan : cloud.scans) {
        const auto k = static_cast<std::size_t>(
            std::upper_bound(times.begin(), times.end(), scan.t) - times.begin());
        passes[k].scans.push_back(scan);
    }
    std::erase_if(passes, [](const RecordingPointCloud& p) { return p.scans.empty(); });
    for (RecordingPointCloud& pass : passes) {
        double sum = 0.0;
        std::size_t n = 0;
        for (const ProjectedScan& scan : pass.scans) {
            for (const Eigen::Vector3d& p : scan.points_w) sum += (p - scan.sensor_w).norm(), ++n;
        }
        pass.mean_range_m = n == 0 ? 0.0 : sum / static_cast<double>(n);
    }
    return passes;
}

LandingPass AnalyseLandingPass(RecordingPointCloud cloud, LandingZoneConfig config,
                               const ScanFlatnessConfig& flatness, std::string label) {
    if (cloud.scans.empty() || cloud.Points() == 0) {
        throw Error("landing pass " + label + ": no scan with a return to map");
    }
    if (!config.cell_m)
        config.scanner = ScannerGeometry{cloud.angular_resolution_rad, cloud.mean_range_m};
    LandingPass pass;
    pass.label = std::move(label);
    pass.t_from_s = cloud.scans.front().t;
    pass.t_to_s = cloud.scans.back().t;
    pass.zone = FindLandingZone(cloud.AllPoints(), config);
    pass.flatness.reserve(cloud.scans.size());
    for (const ProjectedScan& scan : cloud.scans)
        pass.flatness.push_back(CheckScanFlatness(scan, flatness));
    pass.hover_scan = HoverScan(cloud.scans);
    const ScanFlatness& hover = pass.flatness[pass.hover_scan];
    for (std::size_t i = 0; i < hover.s_m.size(); ++i) {
        const double distance = std::abs(hover.s_m[i]);
        if (!hover.above_ground[i] || distance <= flatness.half_width_m) continue;
        LandingPass::SideObstacles& side = hover.s_m[i] > 0 ? pass.hover_left : pass.hover_right;
        side.nearest_m = side.returns == 0 ? distance : std::min(side.nearest_m, distance);
        side.tallest_m =
            std::max(side.tallest_m, hover.z_m[i] - (hover.line_a * hover.s_m[i] + hover.line_b));
        ++side.returns;
    }
    pass.cloud = std::move(cloud);
    return pass;
}

std::vector<double> ObscurantEventTimes(const std::filesystem::path& recording_dir) {
    const recording::RecordingMetadata metadata = recording::ReadRecordingMetadata(recording_dir);
    const nlohmann::json unknown = nlohmann::json::parse(metadata.unknown_json);
    std::vector<double> times;
    if (!unknown.contains("run") || !unknown["run"].contains("events")) return times;
    for (const nlohmann::json& event : unknown["run"]["events"]) {
        if (event.value("kind", "") == "obscurant" && event.contains("t") &&
            event["t"].is_number()) {
            times.push_back(event["t"].get<double>());
        }
    }
    std::sort(times.begin(), times.end());
    return times;
}

}  // namespace sistr::landing
