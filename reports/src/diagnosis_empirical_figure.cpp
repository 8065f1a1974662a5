// Spec 6.1's figure: an empirical effect's residual against its variable, before the term (the
// final model without it) and after (the final model), each as the binned mean with a band of
// +-1 sd, and the fitted term itself, so a reader sees the pattern and that it is gone.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "diagnosis_figures.hpp"
#include "plplot_canvas.hpp"
#include "sistr/core/error.hpp"

namespace sistr::reports {
namespace {

std::vector<PLFLT> Cm(const std::vector<double>& m) {
    std::vector<PLFLT> cm;
    for (double v : m) cm.push_back(v * kCmPerM);
    return cm;
}

// The band mean +- sd as one closed outline, dashed, in series `series`'s colour.
void Band(PlplotCanvas& canvas, const std::vector<PLFLT>& x, const std::vector<double>& mean,
          const std::vector<double>& sd, int series) {
    std::vector<PLFLT> px, py;
    for (std::size_t i = 0; i < x.size(); ++i) {
        px.push_back(x[i]);
        py.push_back((mean[i] + sd[i]) * kCmPerM);
    }
    for (std::size_t i = x.size(); i-- > 0;) {
        px.push_back(x[i]);
        py.push_back((mean[i] - sd[i]) * kCmPerM);
    }
    canvas.Series(series);
    plstream& pls = canvas.Stream();
    pls.lsty(2);
    pls.line(static_cast<PLINT>(px.size()), px.data(), py.data());
    pls.lsty(1);
}

}  // namespace

void WriteEmpiricalProfile(const diagnose::EmpiricalProfile& p, const std::string& title,
                           const std::filesystem::path& png) {
    const std::size_t n = p.v.size();
    if (n < 2 || p.before_mean_m.size() != n || p.after_mean_m.size() != n ||
        p.before_sd_m.size() != n || p.after_sd_m.size() != n || p.term_m.size() != n)
        throw Error(png.string() + ": an empirical profile needs two bins or more, " +
                    "every series as long as the variable's (" + std::to_string(n) + ")");
    const std::vector<PLFLT> x(p.v.begin(), p.v.end());
    double lo = 0.0, hi = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        lo = std::min(
            {lo, p.before_mean_m[i] - p.before_sd_m[i], p.after_mean_m[i] - p.after_sd_m[i]});
        hi = std::max(
            {hi, p.before_mean_m[i] + p.before_sd_m[i], p.after_mean_m[i] + p.after_sd_m[i]});
    }
    const double mid = 0.5 * (lo + hi) * kCmPerM, half = std::max(0.55 * (hi - lo) * kCmPerM, 0.1);
    const double x0 = x.front(), x1 = std::max(x.back(), x0 + 1e-9);

    PlplotCanvas canvas(png, kEmpiricalProfileWidthPx, kEmpiricalProfileHeightPx);
    plstream& pls = canvas.Stream();
    pls.adv(0);
    pls.vpor(0.09, 0.97, 0.12, 0.88);
    pls.wind(x0, x1, mid - half, mid + half);
    canvas.Foreground();
    pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    const std::string variable(diagnose::VariableName(p.variable));
    pls.lab(variable.c_str(), "residual (cm)", title.c_str());
    Band(canvas, x, p.before_mean_m, p.before_sd_m, 1);
    Band(canvas, x, p.after_mean_m, p.after_sd_m, 0);
    const std::vector<PLFLT> before = Cm(p.before_mean_m), after = Cm(p.after_mean_m),
                             term = Cm(p.term_m);
    canvas.Series(1);
    pls.width(2.0);
    pls.line(static_cast<PLINT>(n), x.data(), before.data());
    canvas.Series(0);
    pls.line(static_cast<PLINT>(n), x.data(), after.data());
    canvas.Series(2);
    pls.width(1.0);
    pls.line(static_cast<PLINT>(n), x.data(), term.data());
    canvas.Series(1);
    pls.mtex("t", -1.5, 0.02, 0.0, "before the term: mean, +-1 sd dashed");
    canvas.Series(0);
    pls.mtex("t", -3.0, 0.02, 0.0, "after: mean, +-1 sd dashed");
    canvas.Series(2);
    pls.mtex("t", -4.5, 0.02, 0.0, "the fitted term");
    canvas.Foreground();
}

}  // namespace sistr::reports
