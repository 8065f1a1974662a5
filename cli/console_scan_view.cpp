#include "console_scan_view.hpp"

#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>

#include "sistr/landing/landing_scan_flatness.hpp"
#include "sistr/landing/scan_projection.hpp"

namespace sistr::cli {
namespace {

console::BeamClass ClassOf(const landing::ScanFlatness& flatness, std::size_t k,
                           double half_width_m) {
    const bool beneath = std::abs(flatness.s_m[k]) <= half_width_m;
    if (beneath && flatness.flat) return console::BeamClass::kFlatBeneath;
    if (flatness.above_ground[k]) return console::BeamClass::kAboveGround;
    return beneath ? console::BeamClass::kBeneath : console::BeamClass::kGroundBeside;
}

}  // namespace

console::ScanDescriber MakeScanDescriber(const recording::SensorInfo& sensor) {
    auto geometry = std::make_shared<const landing::ScanGeometry>(sensor);
    const double start_deg = sensor.BeamAngleDeg(0);
    const double res_deg = sensor.res_deg;
    return [geometry, start_deg, res_deg](const console::ConsoleScan& scan, const Pose& encoder) {
        const std::span<const std::int32_t> ranges(scan.ranges.data(), scan.beams);
        const landing::ProjectedScan projected = geometry->Project(scan.t_s, encoder, ranges);
        const landing::ScanFlatnessConfig config;
        const landing::ScanFlatness flatness = landing::CheckScanFlatness(projected, config);

        console::ScanView view;
        view.t_s = scan.t_s;
        view.start_deg = start_deg;
        view.res_deg = res_deg;
        view.flat = flatness.flat;
        view.why = flatness.why;
        view.sensor_height_m = projected.sensor_w.z();
        view.half_width_m = config.half_width_m;
        const double no_return = std::numeric_limits<double>::quiet_NaN();
        view.ranges_m.resize(scan.beams);
        view.across_m.assign(scan.beams, no_return);
        view.height_m.assign(scan.beams, no_return);
        view.classes.assign(scan.beams, static_cast<char>(console::BeamClass::kNoReturn));
        for (std::size_t i = 0; i < scan.beams; ++i)
            view.ranges_m[i] = ranges[i] * geometry->MetresPerUnit();
        // The flatness check lists returns only, in the projected scan's order.
        for (std::size_t k = 0; k < projected.beams.size(); ++k) {
            const auto beam = static_cast<std::size_t>(projected.beams[k]);
            view.across_m[beam] = flatness.s_m[k];
            view.height_m[beam] = flatness.z_m[k];
            view.classes[beam] = static_cast<char>(ClassOf(flatness, k, config.half_width_m));
        }
        return view;
    };
}

}  // namespace sistr::cli
