#include "sistr/reports/range_histogram_figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "plplot_canvas.hpp"

namespace sistr::reports {
namespace {

constexpr double kBinCm = 0.5;  // half the 1 cm unit of a cm-mode LMS, finer than every sd seen

std::string Legend(const RangeStatistics& r) {
    char text[200];
    std::snprintf(text, sizeof(text), "%s: n %zu, mean %.2f cm, sd %.2f cm, no return %.1f%%",
                  r.name.c_str(), r.ranges_m.size(), r.mean_m * kCmPerM, r.sd_m * kCmPerM,
                  100.0 * r.NoReturnFraction());
    return text;
}

}  // namespace

void WriteRangeHistogramFigure(const std::vector<RangeStatistics>& runs,
                               const std::filesystem::path& png) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const RangeStatistics& r : runs) {
        if (r.ranges_m.empty()) continue;
        const auto [min, max] = std::minmax_element(r.ranges_m.begin(), r.ranges_m.end());
        lo = std::min(lo, *min * kCmPerM - 4.0 * std::max(r.sd_m * kCmPerM, 1.0));
        hi = std::max(hi, *max * kCmPerM + 4.0 * std::max(r.sd_m * kCmPerM, 1.0));
    }
    if (!std::isfinite(lo)) lo = 0.0, hi = 100.0;
    lo = std::floor(lo / kBinCm) * kBinCm;
    hi = std::ceil(hi / kBinCm) * kBinCm;
    const int bins = std::max(1, static_cast<int>(std::lround((hi - lo) / kBinCm)));

    std::vector<std::vector<double>> counts;
    double peak = 1.0;
    for (const RangeStatistics& r : runs) {
        std::vector<double> c(static_cast<std::size_t>(bins), 0.0);
        for (double m : r.ranges_m) {
            const int bin = static_cast<int>(std::floor((m * kCmPerM - lo) / kBinCm));
            c[static_cast<std::size_t>(std::clamp(bin, 0, bins - 1))] += 1.0;
        }
        peak = std::max(peak, *std::max_element(c.begin(), c.end()));
        counts.push_back(std::move(c));
    }

    PlplotCanvas canvas(png, 1000, 620);
    plstream& pls = canvas.Stream();
    pls.env(lo, hi, 0.0, peak * 1.25, 0, 0);
    pls.lab("reported range (cm)", "count per 0.5 cm",
            "LMS200 range histogram (seed paper Fig. 6)");
    for (std::size_t i = 0; i < runs.size(); ++i) {
        canvas.Series(static_cast<int>(i));
        std::vector<PLFLT> x, y;
        for (int b = 0; b < bins; ++b) {
            // A step outline of the histogram.
            x.push_back(lo + b * kBinCm);
            y.push_back(counts[i][static_cast<std::size_t>(b)]);
            x.push_back(lo + (b + 1) * kBinCm);
            y.push_back(counts[i][static_cast<std::size_t>(b)]);
        }
        pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
        const RangeStatistics& r = runs[i];
        if (r.ranges_m.size() > 1 && r.sd_m > 0.0) {
            // The fitted normal curve, scaled to counts per bin.
            const double mu = r.mean_m * kCmPerM, sigma = r.sd_m * kCmPerM;
            const double scale =
                static_cast<double>(r.ranges_m.size()) * kBinCm / (sigma * std::sqrt(2.0 * M_PI));
            std::vector<PLFLT> cx, cy;
            for (int k = 0; k <= 400; ++k) {
                const double xv = lo + (hi - lo) * k / 400.0;
                cx.push_back(xv);
                cy.push_back(scale * std::exp(-0.5 * std::pow((xv - mu) / sigma, 2)));
            }
            pls.lsty(2);
            pls.line(static_cast<PLINT>(cx.size()), cx.data(), cy.data());
            pls.lsty(1);
        }
        pls.schr(0.0, 0.7);
        pls.mtex("t", -1.5 - 1.3 * static_cast<double>(i), 0.02, 0.0, Legend(r).c_str());
        pls.schr(0.0, 1.0);
    }
    canvas.Foreground();
}

}  // namespace sistr::reports
