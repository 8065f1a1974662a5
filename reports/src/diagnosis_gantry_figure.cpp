// The gantry tracking residuals of the diagnosis: encoder minus what the model predicts, per
// axis, before and after the effects.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "diagnosis_figures.hpp"
#include "plplot_canvas.hpp"
#include "sistr/core/axis.hpp"
#include "sistr/core/error.hpp"

namespace sistr::reports {
namespace {

// Beyond this many groups the samples are drawn as each group's extremes: a 1200 px figure
// shows no more, and a spike (a stiction jump) must not vanish in the decimation.
constexpr std::size_t kMaxDrawnGroups = 2000;
constexpr int kMarginPx = 60;

bool AnyNonzero(const std::vector<float>& v) {
    return std::any_of(v.begin(), v.end(), [](float x) { return x != 0.0f && std::isfinite(x); });
}

struct Series {
    std::vector<PLFLT> t, v;
};

// Each group's minimum and maximum in time order, in milli-units.
Series Envelope(const std::vector<double>& t, const std::vector<float>& v) {
    Series s;
    const std::size_t group =
        std::max<std::size_t>(1, (t.size() + kMaxDrawnGroups - 1) / kMaxDrawnGroups);
    for (std::size_t first = 0; first < t.size(); first += group) {
        const std::size_t last = std::min(t.size(), first + group);
        std::size_t lo = first, hi = first;
        for (std::size_t i = first; i < last; ++i) {
            if (!std::isfinite(v[i])) continue;
            if (!std::isfinite(v[lo]) || v[i] < v[lo]) lo = i;
            if (!std::isfinite(v[hi]) || v[i] > v[hi]) hi = i;
        }
        if (!std::isfinite(v[lo])) continue;
        for (std::size_t i : {std::min(lo, hi), std::max(lo, hi)}) {
            s.t.push_back(t[i]);
            s.v.push_back(v[i] * kMilli);
        }
    }
    return s;
}

double Rms(const std::vector<float>& v) {
    double sum = 0.0;
    std::size_t n = 0;
    for (float x : v)
        if (std::isfinite(x)) sum += static_cast<double>(x) * x, ++n;
    return n == 0 ? 0.0 : std::sqrt(sum / static_cast<double>(n));
}

std::size_t AxisIndex(const diagnose::Diagnosis& d, const std::string& name) {
    return static_cast<std::size_t>(std::find(d.gantry_axes.begin(), d.gantry_axes.end(), name) -
                                    d.gantry_axes.begin());
}

}  // namespace

std::vector<std::string> GantryAxesWithResiduals(const diagnose::Diagnosis& d) {
    std::vector<std::string> axes;
    for (std::size_t a = 0; a < d.gantry_axes.size(); ++a) {
        const bool before =
            a < d.gantry_residual_before.size() && AnyNonzero(d.gantry_residual_before[a]);
        const bool after =
            a < d.gantry_residual_after.size() && AnyNonzero(d.gantry_residual_after[a]);
        if (before || after) axes.push_back(d.gantry_axes[a]);
    }
    return axes;
}

void WriteGantryResiduals(const diagnose::Diagnosis& d, const std::filesystem::path& png) {
    const std::vector<std::string> axes = GantryAxesWithResiduals(d);
    if (axes.empty() || d.gantry_t.empty())
        throw Error(png.string() + ": no gantry residual to draw");
    for (const std::string& name : axes) {
        const std::size_t a = AxisIndex(d, name);
        for (const auto* series : {&d.gantry_residual_before[a], &d.gantry_residual_after[a]}) {
            if (series->size() != d.gantry_t.size()) {
                throw Error(png.string() + ": axis " + name + " has " +
                            std::to_string(series->size()) + " residuals for " +
                            std::to_string(d.gantry_t.size()) + " gantry samples");
            }
        }
        if (!AxisFromName(name)) throw Error(png.string() + ": unknown gantry axis '" + name + "'");
    }
    const int height = kGantryResidualPanelHeightPx * static_cast<int>(axes.size()) + kMarginPx;
    const double t0 = d.gantry_t.front(), t1 = std::max(d.gantry_t.back(), t0 + 1e-6);

    PlplotCanvas canvas(png, kGantryResidualWidthPx, height);
    plstream& pls = canvas.Stream();
    pls.adv(0);
    pls.schr(0.0, 0.6);
    for (std::size_t p = 0; p < axes.size(); ++p) {
        const std::size_t a = AxisIndex(d, axes[p]);
        const bool angular = IsAngular(*AxisFromName(axes[p]));
        const Series before = Envelope(d.gantry_t, d.gantry_residual_before[a]);
        const Series after = Envelope(d.gantry_t, d.gantry_residual_after[a]);
        double lo = 0.0, hi = 0.0;
        for (const Series* s : {&before, &after}) {
            for (PLFLT v : s->v) lo = std::min(lo, v), hi = std::max(hi, v);
        }
        const double mid = 0.5 * (lo + hi), half = std::max(0.55 * (hi - lo), 0.01);

        // Panel p from the top, in page fractions: its heading above, the time axis below.
        const double top_px =
            0.5 * kMarginPx + kGantryResidualPanelHeightPx * static_cast<double>(p);
        const double panel_top = 1.0 - top_px / height;
        const double panel_bottom =
            panel_top - static_cast<double>(kGantryResidualPanelHeightPx) / height;
        pls.vpor(0.08, 0.98, panel_bottom + 45.0 / height, panel_top - 30.0 / height);
        pls.wind(t0, t1, mid - half, mid + half);
        canvas.Foreground();
        pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
        const std::string unit = angular ? "mrad" : "mm";
        pls.mtex("l", 3.5, 0.5, 0.5, (axes[p] + " (" + unit + ")").c_str());
        if (p + 1 == axes.size()) pls.mtex("b", 2.8, 0.5, 0.5, "t (s)");
        pls.mtex("t", 0.8, 0.0, 0.0, (axes[p] + ": encoder - predicted").c_str());
        canvas.Series(1);
        pls.line(static_cast<PLINT>(before.t.size()), before.t.data(), before.v.data());
        canvas.Series(0);
        pls.line(static_cast<PLINT>(after.t.size()), after.t.data(), after.v.data());
        char legend[120];
        std::snprintf(legend, sizeof(legend), "before: rms %.3f %s",
                      Rms(d.gantry_residual_before[a]) * kMilli, unit.c_str());
        canvas.Series(1);
        pls.mtex("t", 0.8, 0.74, 1.0, legend);
        std::snprintf(legend, sizeof(legend), "after the effects: rms %.3f %s",
                      Rms(d.gantry_residual_after[a]) * kMilli, unit.c_str());
        canvas.Series(0);
        pls.mtex("t", 0.8, 1.0, 1.0, legend);
    }
    canvas.Foreground();
    pls.schr(0.0, 1.0);
}

}  // namespace sistr::reports
