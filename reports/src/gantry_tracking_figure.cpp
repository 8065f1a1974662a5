#include "sistr/reports/gantry_tracking_figure.hpp"

#include <algorithm>
#include <cmath>

#include "plplot_canvas.hpp"

namespace sistr::reports {
namespace {

// Rows beyond this are decimated for drawing only: a 1200 px figure shows no more.
constexpr std::size_t kMaxDrawnSamples = 4000;

struct Range {
    double lo, hi;
};

// A y range that contains the data with a margin, and is never empty.
Range Padded(const std::vector<PLFLT>& a, const std::vector<PLFLT>& b, double min_span) {
    double lo = *std::min_element(a.begin(), a.end()), hi = *std::max_element(a.begin(), a.end());
    if (!b.empty()) {
        lo = std::min(lo, *std::min_element(b.begin(), b.end()));
        hi = std::max(hi, *std::max_element(b.begin(), b.end()));
    }
    const double mid = 0.5 * (lo + hi), half = std::max(0.5 * (hi - lo) * 1.1, 0.5 * min_span);
    return {mid - half, mid + half};
}

}  // namespace

void WriteGantryTrackingFigure(const std::vector<GantrySample>& samples, const std::string& title,
                               const std::filesystem::path& png) {
    const std::size_t step = std::max<std::size_t>(1, samples.size() / kMaxDrawnSamples);
    std::vector<PLFLT> t;
    for (std::size_t i = 0; i < samples.size(); i += step) t.push_back(samples[i].t);
    const auto n = static_cast<PLINT>(t.size());
    const double t0 = t.front(), t1 = std::max(t.back(), t.front() + 1e-6);

    PlplotCanvas canvas(png, kTrackingFigureWidthPx, kTrackingFigureHeightPx);
    plstream& pls = canvas.Stream();
    pls.ssub(2, 3);
    pls.schr(0.0, 0.75);
    for (Axis axis : kAllAxes) {
        std::vector<PLFLT> cmd, enc, diff;
        for (std::size_t i = 0; i < samples.size(); i += step) {
            cmd.push_back(samples[i].commanded[axis]);
            enc.push_back(samples[i].encoder[axis]);
            diff.push_back((samples[i].encoder[axis] - samples[i].commanded[axis]) * kMilli);
        }
        const std::string name(AxisName(axis));
        const std::string unit(AxisUnit(axis));
        pls.adv(0);

        // Upper: commanded (solid) and encoder (dashed) poses.
        canvas.Foreground();
        pls.vpor(0.14, 0.95, 0.47, 0.88);
        const Range pose = Padded(cmd, enc, 0.01);
        pls.wind(t0, t1, pose.lo, pose.hi);
        pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
        const std::string heading = (axis == Axis::kX ? title + " - " : std::string()) + name;
        pls.lab("", (name + " (" + unit + ")").c_str(), heading.c_str());
        // The encoder first, so that the setpoint stays visible over its noise.
        canvas.Series(1);
        pls.lsty(2);
        pls.line(n, t.data(), enc.data());
        pls.lsty(1);
        canvas.Series(0);
        pls.line(n, t.data(), cmd.data());
        canvas.Series(0);
        pls.mtex("t", -1.2, 0.03, 0.0, "commanded");
        canvas.Series(1);
        pls.mtex("t", -2.4, 0.03, 0.0, "encoder (dashed)");

        // Lower: encoder minus commanded.
        canvas.Foreground();
        pls.vpor(0.14, 0.95, 0.1, 0.36);
        const Range err = Padded(diff, {}, 0.2);
        pls.wind(t0, t1, err.lo, err.hi);
        pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
        pls.lab("time (s)", ("enc - cmd (m" + unit + ")").c_str(), "");
        canvas.Series(2);
        pls.line(n, t.data(), diff.data());
    }
    canvas.Foreground();
    pls.schr(0.0, 1.0);
}

}  // namespace sistr::reports
