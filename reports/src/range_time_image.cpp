#include "sistr/reports/range_time_image.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "plplot_canvas.hpp"
#include "sistr/core/error.hpp"

namespace sistr::reports {
namespace {

// Rows beyond this are averaged away for drawing only (a 700 px image shows no more); a
// no-return survives only where the whole group is no-returns.
constexpr std::size_t kMaxDrawnScans = 600;

}  // namespace

void WriteRangeTimeImage(const recording::ScanTable& scans, const recording::SensorInfo& sensor,
                         const std::string& title, const std::filesystem::path& png) {
    if (scans.Scans() == 0 || scans.beams != sensor.BeamCount()) {
        throw Error(png.string() + ": no scans of " + std::to_string(sensor.BeamCount()) +
                    " beams to draw");
    }
    const double metres = recording::MetresPerUnit(sensor.units);
    const int nx = scans.beams;
    const std::size_t group = (scans.Scans() + kMaxDrawnScans - 1) / kMaxDrawnScans;
    const int ny = static_cast<int>((scans.Scans() + group - 1) / group);
    PlplotGrid grid(nx, ny);
    double lo = INFINITY, hi = -INFINITY;
    for (int y = 0; y < ny; ++y) {
        const std::size_t first = static_cast<std::size_t>(y) * group;
        const std::size_t last = std::min(scans.Scans(), first + group);
        for (int x = 0; x < nx; ++x) {
            double sum = 0.0;
            int returns = 0;
            for (std::size_t s = first; s < last; ++s) {
                const std::int32_t r = scans.Row(s)[static_cast<std::size_t>(x)];
                if (r != 0) sum += r * metres, ++returns;
            }
            const double mean = returns == 0 ? 0.0 : sum / returns;
            grid.At(x, y) = mean;
            if (returns != 0) lo = std::min(lo, mean), hi = std::max(hi, mean);
        }
    }
    if (!std::isfinite(lo)) lo = 0.0, hi = sensor.max_range_m;
    if (hi - lo < 0.01) lo -= 0.005, hi += 0.005;

    const double half_res = 0.5 * sensor.res_deg;
    const double x0 = sensor.BeamAngleDeg(0) - half_res,
                 x1 = sensor.BeamAngleDeg(nx - 1) + half_res;
    const double t0 = scans.t.front();
    const double t1 = scans.Scans() > 1 ? scans.t.back() : t0 + 1.0;

    PlplotCanvas canvas(png, kRangeTimeWidthPx, kRangeTimeHeightPx);
    plstream& pls = canvas.Stream();
    SetViridis(pls);
    pls.adv(0);
    pls.vpor(0.09, 0.80, 0.1, 0.9);
    pls.wind(x0, x1, t0, t1);
    // No-returns: the box is filled with grey, and the image leaves range 0 undrawn over it.
    pls.scol0(14, 150, 150, 150);
    pls.col0(14);
    std::array<PLFLT, 4> bx = {x0, x1, x1, x0}, by = {t0, t0, t1, t1};
    pls.fill(4, bx.data(), by.data());
    const double zmin = std::max(lo, 1e-9);
    pls.image(grid.columns.data(), nx, ny, x0, x1, t0, t1, zmin, hi, x0, x1, t0, t1);
    canvas.Foreground();
    pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pls.lab("beam angle (deg)", "time (s)", (title + ": range against time").c_str());

    // The colour bar: the colour map as an image beside its range axis.
    PlplotGrid bar(2, 256);
    for (int y = 0; y < 256; ++y) bar.At(0, y) = bar.At(1, y) = lo + (hi - lo) * y / 255.0;
    pls.vpor(0.86, 0.89, 0.25, 0.9);
    pls.wind(0.0, 1.0, lo, hi);
    pls.image(bar.columns.data(), 2, 256, 0.0, 1.0, lo, hi, lo, hi, 0.0, 1.0, lo, hi);
    pls.box("bc", 0.0, 0, "bcmstv", 0.0, 0);
    pls.mtex("r", 5.0, 0.5, 0.5, "range (m)");
    pls.vpor(0.86, 0.89, 0.1, 0.15);
    pls.wind(0.0, 1.0, 0.0, 1.0);
    pls.col0(14);
    std::array<PLFLT, 4> px = {0, 1, 1, 0}, py = {0, 0, 1, 1};
    pls.fill(4, px.data(), py.data());
    canvas.Foreground();
    pls.box("bc", 0.0, 0, "bc", 0.0, 0);
    pls.mtex("b", 1.5, 0.5, 0.5, "no return");
}

}  // namespace sistr::reports
