#include "diagnosis_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "plplot_canvas.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/statistics.hpp"

namespace sistr::reports {
namespace {

constexpr int kCellGrey = 14;
// plimagefr leaves values outside [zmin, zmax] undrawn: empty cells show the grey beneath.
constexpr PLFLT kUndrawn = 1e30;
constexpr int kHistogramBins = 120;
constexpr int kCurvePoints = 2000;

// ColorBrewer RdBu at five stops, blue for readings short of the model, red for long: diverging
// about a white zero and readable by colour-blind readers.
void SetDiverging(plstream& pls) {
    std::array<PLFLT, 5> pos = {0.0, 0.25, 0.5, 0.75, 1.0};
    std::array<PLFLT, 5> r = {33 / 255.0, 146 / 255.0, 247 / 255.0, 244 / 255.0, 178 / 255.0};
    std::array<PLFLT, 5> g = {102 / 255.0, 197 / 255.0, 247 / 255.0, 165 / 255.0, 24 / 255.0};
    std::array<PLFLT, 5> b = {172 / 255.0, 222 / 255.0, 247 / 255.0, 130 / 255.0, 43 / 255.0};
    pls.scmap1n(256);
    pls.scmap1l(true, 5, pos.data(), r.data(), g.data(), b.data(), nullptr);
}

void FillBox(plstream& pls, double x0, double x1, double y0, double y1) {
    std::array<PLFLT, 4> x = {x0, x1, x1, x0}, y = {y0, y0, y1, y1};
    pls.fill(4, x.data(), y.data());
}

void ColourBar(PlplotCanvas& canvas) {
    plstream& pls = canvas.Stream();
    const double lo = -kResidualClampSigma, hi = kResidualClampSigma;
    PlplotGrid bar(2, 256, kUndrawn);
    for (int y = 0; y < 256; ++y) bar.At(0, y) = bar.At(1, y) = lo + (hi - lo) * y / 255.0;
    pls.vpor(0.86, 0.89, 0.25, 0.9);
    pls.wind(0.0, 1.0, lo, hi);
    pls.imagefr(bar.columns.data(), 2, 256, 0.0, 1.0, lo, hi, lo, hi, lo, hi, nullptr, nullptr);
    canvas.Foreground();
    pls.box("bc", 0.0, 0, "bcmstv", 0.0, 0);
    pls.mtex("r", 5.0, 0.5, 0.5, "(reading - model) / sd, clamped");
    pls.vpor(0.86, 0.89, 0.1, 0.15);
    pls.wind(0.0, 1.0, 0.0, 1.0);
    pls.col0(kCellGrey);
    FillBox(pls, 0.0, 1.0, 0.0, 1.0);
    canvas.Foreground();
    pls.box("bc", 0.0, 0, "bc", 0.0, 0);
    pls.mtex("b", 1.5, 0.5, 0.5, "no value");
}

struct Summary {
    std::size_t n = 0;
    double rms = 0.0;
};

Summary Summarise(const std::vector<double>& cm) {
    Summary s{cm.size(), 0.0};
    for (double v : cm) s.rms += v * v;
    if (!cm.empty()) s.rms = std::sqrt(s.rms / static_cast<double>(cm.size()));
    return s;
}

std::vector<double> Centimetres(const std::vector<float>& m) {
    std::vector<double> cm;
    cm.reserve(m.size());
    for (float v : m)
        if (std::isfinite(v)) cm.push_back(v * kCmPerM);
    return cm;
}

struct Span {
    double lo, hi;
};

// The residuals drawn: the central 99 % of both sets with a 10 % margin, and at least +-6 of the
// larger sd, so that a few gross outliers do not squash the core, while a bulk far from zero
// (every reading short in smoke) is drawn where it is.
Span DrawnSpanCm(std::vector<double> all, double sd_cm) {
    Span s{-6.0 * sd_cm, 6.0 * sd_cm};
    if (all.empty()) return s;
    const double q_lo = LowerQuantile(all, 0.005), q_hi = LowerQuantile(std::move(all), 0.995);
    const double margin = 0.1 * (q_hi - q_lo);
    return {std::min(s.lo, q_lo - margin), std::max(s.hi, q_hi + margin)};
}

// The normal curve's height in counts per bin of `width`.
double CurvePeak(std::size_t n, double width, double sd) {
    return static_cast<double>(n) * width / (sd * std::sqrt(2.0 * M_PI));
}

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
    char text[200];
    std::snprintf(text, sizeof(text), format, a, b, c);
    return text;
}

}  // namespace

void WriteResidualImage(const diagnose::ResidualImage& image, const std::string& title,
                        const std::filesystem::path& png) {
    if (image.rows < 1 || image.cols < 1 ||
        image.values.size() !=
            static_cast<std::size_t>(image.rows) * static_cast<std::size_t>(image.cols)) {
        throw Error(png.string() + ": the residual image has " +
                    std::to_string(image.values.size()) + " values for " +
                    std::to_string(image.rows) + " x " + std::to_string(image.cols) +
                    " cells; expected rows * cols and at least one of each");
    }
    PlplotGrid grid(image.cols, image.rows, kUndrawn);
    for (int y = 0; y < image.rows; ++y) {
        for (int x = 0; x < image.cols; ++x) {
            const float v =
                image.values[static_cast<std::size_t>(y) * static_cast<std::size_t>(image.cols) +
                             static_cast<std::size_t>(x)];
            if (std::isfinite(v))
                grid.At(x, y) = std::clamp<double>(v, -kResidualClampSigma, kResidualClampSigma);
        }
    }
    const double x0 = -0.5, x1 = image.cols - 0.5;
    const double t0 = image.t0, t1 = image.t1 > image.t0 ? image.t1 : image.t0 + 1.0;

    PlplotCanvas canvas(png, kResidualImageWidthPx, kResidualImageHeightPx);
    plstream& pls = canvas.Stream();
    SetDiverging(pls);
    pls.scol0(kCellGrey, 150, 150, 150);
    pls.adv(0);
    pls.vpor(0.09, 0.80, 0.1, 0.9);
    pls.wind(x0, x1, t0, t1);
    pls.col0(kCellGrey);
    FillBox(pls, x0, x1, t0, t1);
    // imagefr with the colour range fixed at the clamp: plimage would scale the colours to the
    // data's own extremes, which include the undrawn cells.
    pls.imagefr(grid.columns.data(), image.cols, image.rows, x0, x1, t0, t1, -kResidualClampSigma,
                kResidualClampSigma, -kResidualClampSigma, kResidualClampSigma, nullptr, nullptr);
    canvas.Foreground();
    pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pls.lab("beam", "t (s)", title.c_str());
    ColourBar(canvas);
}

void WriteResidualHistogram(const std::vector<float>& before_m, const std::vector<float>& after_m,
                            double nominal_sd_m, double final_sd_m,
                            const std::filesystem::path& png) {
    const std::array<std::vector<double>, 2> sets = {Centimetres(before_m), Centimetres(after_m)};
    if (sets[0].empty() && sets[1].empty())
        throw Error(png.string() + ": no scan residual to draw");
    const std::array<double, 2> sd_cm = {nominal_sd_m * kCmPerM, final_sd_m * kCmPerM};
    std::vector<double> all = sets[0];
    all.insert(all.end(), sets[1].begin(), sets[1].end());
    const Span span = DrawnSpanCm(std::move(all), std::max(sd_cm[0], sd_cm[1]));
    const double width = (span.hi - span.lo) / kHistogramBins;

    std::array<std::vector<double>, 2> counts;
    std::array<std::size_t, 2> beyond = {0, 0};
    double peak = 1.0;
    for (std::size_t i = 0; i < 2; ++i) {
        counts[i].assign(kHistogramBins, 0.0);
        for (double v : sets[i]) {
            const int bin = static_cast<int>(std::floor((v - span.lo) / width));
            if (bin < 0 || bin >= kHistogramBins) {
                ++beyond[i];
                continue;
            }
            counts[i][static_cast<std::size_t>(bin)] += 1.0;
        }
        peak = std::max(peak, *std::max_element(counts[i].begin(), counts[i].end()));
        if (sd_cm[i] > 0.0) peak = std::max(peak, CurvePeak(sets[i].size(), width, sd_cm[i]));
    }
    // Counts on a log axis: empty bins drop to the floor (half a count), below every real bin;
    // room above the highest bin or curve for the legend.
    const double floor_log = std::log10(0.5), top_log = std::log10(peak) + 0.6;

    PlplotCanvas canvas(png, kResidualHistogramWidthPx, kResidualHistogramHeightPx);
    plstream& pls = canvas.Stream();
    pls.adv(0);
    pls.vpor(0.1, 0.95, 0.12, 0.9);
    pls.wind(span.lo, span.hi, floor_log, top_log);
    pls.box("bcnst", 0.0, 0, "bclnstv", 0.0, 0);
    pls.lab("residual, reading - model, scaled to the model's range sd (cm)",
            Format("count per %.2f cm bin", width).c_str(),
            "Scan residuals before and after the effects, with the noise model");
    const std::array<const char*, 2> names = {"before (nominal)", "after the effects"};
    for (std::size_t i = 0; i < 2; ++i) {
        canvas.Series(static_cast<int>(i));
        std::vector<PLFLT> x, y;
        for (int b = 0; b < kHistogramBins; ++b) {
            const double c = counts[i][static_cast<std::size_t>(b)];
            const double level = c > 0.0 ? std::log10(c) : floor_log;
            x.push_back(span.lo + b * width);
            y.push_back(level);
            x.push_back(span.lo + (b + 1) * width);
            y.push_back(level);
        }
        pls.width(i == 0 ? 2.0 : 1.0);
        pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
        pls.width(1.0);
        const Summary s = Summarise(sets[i]);
        if (s.n > 0 && sd_cm[i] > 0.0) {
            const double scale = CurvePeak(s.n, width, sd_cm[i]);
            std::vector<PLFLT> cx, cy;
            // Fine enough for a curve a few bins wide when the span is wide.
            for (int k = 0; k <= kCurvePoints; ++k) {
                const double v = span.lo + (span.hi - span.lo) * k / kCurvePoints;
                cx.push_back(v);
                cy.push_back(
                    std::log10(std::max(scale * std::exp(-0.5 * std::pow(v / sd_cm[i], 2)), 1e-3)));
            }
            pls.lsty(i == 0 ? 2 : 3);
            pls.line(static_cast<PLINT>(cx.size()), cx.data(), cy.data());
            pls.lsty(1);
        }
        pls.schr(0.0, 0.75);
        const std::string legend =
            std::string(names[i]) +
            Format(": n %.0f, rms %.2f cm, curve N(0, %.2f cm)", static_cast<double>(s.n), s.rms,
                   sd_cm[i]) +
            (beyond[i] > 0 ? Format("; %.0f off the axis", static_cast<double>(beyond[i]))
                           : std::string());
        pls.mtex("t", -1.5 - 1.4 * static_cast<double>(i), 0.02, 0.0, legend.c_str());
        pls.schr(0.0, 1.0);
    }
    canvas.Foreground();
}

}  // namespace sistr::reports
