#include "campaign_figure.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include "plplot_canvas.hpp"

namespace sistr::reports {
namespace {

// One panel's points: x, the mean and the spread across runs, in the unit drawn.
struct PanelSeries {
    std::vector<PLFLT> x, y, low, high;
};

PanelSeries Series(const CampaignStatistics& stats, const std::vector<double>& xs,
                   const std::function<std::optional<AcrossRuns>(const CampaignPoint&)>& pick,
                   double scale) {
    PanelSeries s;
    for (std::size_t i = 0; i < stats.points.size(); ++i) {
        const std::optional<AcrossRuns> v = pick(stats.points[i]);
        if (!v) continue;  // no run of this value had a number (no returns at all)
        s.x.push_back(xs[i]);
        s.y.push_back(v->mean * scale);
        s.low.push_back((v->mean - v->sd) * scale);
        s.high.push_back((v->mean + v->sd) * scale);
    }
    return s;
}

void Panel(plstream& pls, PlplotCanvas& canvas, const CampaignStatistics& stats,
           const std::vector<double>& xs, bool categorical, const PanelSeries& s,
           const char* y_label, const char* title, double y_top_at_least = 1.0) {
    pls.adv(0);
    pls.vpor(0.1, 0.95, categorical ? 0.2 : 0.15, 0.88);
    const auto [x_lo, x_hi] = std::minmax_element(xs.begin(), xs.end());
    const double x_pad = std::max(0.5, 0.05 * (*x_hi - *x_lo));
    double y_lo = 0.0, y_hi = y_top_at_least;
    for (std::size_t i = 0; i < s.y.size(); ++i) {
        y_lo = std::min(y_lo, s.low[i]);
        y_hi = std::max(y_hi, s.high[i]);
    }
    pls.wind(*x_lo - x_pad, *x_hi + x_pad, y_lo, y_hi + 0.1 * (y_hi - y_lo));
    canvas.Foreground();
    pls.box(categorical ? "bc" : "bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    if (categorical) {
        pls.schr(0.0, 0.75);
        for (std::size_t i = 0; i < xs.size(); ++i) {
            const double at = (xs[i] - (*x_lo - x_pad)) / ((*x_hi + x_pad) - (*x_lo - x_pad));
            pls.mtex("b", 1.5, at, 0.5, stats.points[i].label.c_str());
        }
        pls.schr(0.0, 1.0);
    }
    pls.lab(categorical ? "" : stats.swept_keys.c_str(), y_label, title);
    if (s.x.empty()) return;
    canvas.Series(0);
    pls.line(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data());
    pls.erry(static_cast<PLINT>(s.x.size()), s.x.data(), s.low.data(), s.high.data());
    pls.poin(static_cast<PLINT>(s.x.size()), s.x.data(), s.y.data(), 17);
    canvas.Foreground();
}

}  // namespace

void WriteCampaignFigure(const CampaignStatistics& stats, const std::filesystem::path& png) {
    const bool numeric = std::all_of(stats.points.begin(), stats.points.end(),
                                     [](const CampaignPoint& p) { return p.numeric_value; });
    std::vector<double> xs;
    for (std::size_t i = 0; i < stats.points.size(); ++i)
        xs.push_back(numeric ? *stats.points[i].numeric_value : static_cast<double>(i + 1));

    PlplotCanvas canvas(png, 1000, 1100);
    plstream& pls = canvas.Stream();
    pls.ssub(1, 3);
    const std::string beams = "beams " + std::to_string(stats.beam_first) + "-" +
                              std::to_string(stats.beam_last) + ", mean over runs +- 1 sd";
    const std::string title_mean = stats.campaign + ": mean range of the returns (" + beams + ")";
    Panel(pls, canvas, stats, xs, !numeric,
          Series(
              stats, xs, [](const CampaignPoint& p) { return p.mean_range_m; }, kCmPerM),
          "mean range (cm)", title_mean.c_str());
    Panel(pls, canvas, stats, xs, !numeric,
          Series(
              stats, xs, [](const CampaignPoint& p) { return p.range_sd_m; }, kCmPerM),
          "range sd (cm)", "spread of the returns (seed paper Fig. 6's sd)");
    Panel(
        pls, canvas, stats, xs, !numeric,
        Series(
            stats, xs,
            [](const CampaignPoint& p) { return std::optional<AcrossRuns>(p.no_return_fraction); },
            100.0),
        "no returns (%)", ("no-return share against " + stats.swept_keys).c_str(), 100.0);
}

}  // namespace sistr::reports
