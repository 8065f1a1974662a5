#include "sistr/reports/landing_figures.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "plplot_canvas.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/statistics.hpp"

namespace sistr::reports {
namespace {

constexpr int kWidthPx = 900;
constexpr int kHeightPx = 760;
constexpr int kGrey = 14, kRed = 13, kGreen = 12, kLightGreen = 11, kWhite = 10;

void SetColours(plstream& pls) {
    pls.scol0(kGrey, 170, 170, 170);
    pls.scol0(kRed, 220, 30, 30);
    pls.scol0(kWhite, 255, 255, 255);
    pls.scol0(kGreen, 20, 170, 40);
    pls.scol0(kLightGreen, 205, 240, 205);
}

struct Extent {
    double x0, x1, y0, y1;
};

Extent RasterExtent(const LandingRaster& raster) {
    return {raster.x_mid_m - 0.5 * raster.cols * raster.cell_m,
            raster.x_mid_m + 0.5 * raster.cols * raster.cell_m,
            raster.y_mid_m - 0.5 * raster.rows * raster.cell_m,
            raster.y_mid_m + 0.5 * raster.rows * raster.cell_m};
}

// The colour scale: from the least known value to the 98th percentile (outliers such as the
// cost of a wall would otherwise flatten everything else), and at least 1 cm or 0.01 wide.
std::pair<double, double> ColourRange(const std::vector<double>& values) {
    std::vector<double> known;
    known.reserve(values.size());
    for (double v : values)
        if (std::isfinite(v)) known.push_back(v);
    if (known.empty()) return {0.0, 1.0};
    const double lo = *std::min_element(known.begin(), known.end());
    const double hi = LowerQuantile(std::move(known), 0.98);
    return {lo, std::max(hi, lo + 0.01)};
}

// The largest viewport in the box with the map's aspect ratio (metres equal on both axes).
void MapViewport(plstream& pls, const Extent& e) {
    const double box_x0 = 0.09, box_x1 = 0.80, box_y0 = 0.10, box_y1 = 0.90;
    const double box_w_px = (box_x1 - box_x0) * kWidthPx, box_h_px = (box_y1 - box_y0) * kHeightPx;
    const double aspect = (e.y1 - e.y0) / (e.x1 - e.x0);
    double w = box_w_px, h = box_w_px * aspect;
    if (h > box_h_px) h = box_h_px, w = h / aspect;
    const double cx = 0.5 * (box_x0 + box_x1), cy = 0.5 * (box_y0 + box_y1);
    pls.vpor(cx - 0.5 * w / kWidthPx, cx + 0.5 * w / kWidthPx, cy - 0.5 * h / kHeightPx,
             cy + 0.5 * h / kHeightPx);
    pls.wind(e.x0, e.x1, e.y0, e.y1);
}

void ColourBar(plstream& pls, double lo, double hi, const std::string& label) {
    std::vector<PLFLT> cells(2 * 256);
    std::array<PLFLT*, 2> columns = {cells.data(), cells.data() + 256};
    for (int y = 0; y < 256; ++y) columns[0][y] = columns[1][y] = lo + (hi - lo) * y / 255.0;
    pls.vpor(0.86, 0.89, 0.25, 0.9);
    pls.wind(0.0, 1.0, lo, hi);
    pls.image(columns.data(), 2, 256, 0.0, 1.0, lo, hi, lo, hi, 0.0, 1.0, lo, hi);
    pls.col0(15);
    pls.box("bc", 0.0, 0, "bcmstv", 0.0, 0);
    pls.mtex("r", 5.0, 0.5, 0.5, label.c_str());
    pls.vpor(0.86, 0.89, 0.1, 0.15);
    pls.wind(0.0, 1.0, 0.0, 1.0);
    pls.col0(kGrey);
    std::array<PLFLT, 4> px = {0, 1, 1, 0}, py = {0, 0, 1, 1};
    pls.fill(4, px.data(), py.data());
    pls.col0(15);
    pls.box("bc", 0.0, 0, "bc", 0.0, 0);
    pls.mtex("b", 1.5, 0.5, 0.5, "unknown");
}

void MarkSite(plstream& pls, const LandingSiteMark& site) {
    pls.col0(kRed);
    pls.width(3.0);
    const double r = 0.5 * site.rotor_diameter_m;
    std::array<PLFLT, 2> hx = {site.x_m - 0.3 * r, site.x_m + 0.3 * r}, hy = {site.y_m, site.y_m};
    pls.line(2, hx.data(), hy.data());
    std::array<PLFLT, 2> vx = {site.x_m, site.x_m}, vy = {site.y_m - 0.3 * r, site.y_m + 0.3 * r};
    pls.line(2, vx.data(), vy.data());
    std::vector<PLFLT> cx(101), cy(101);
    for (int i = 0; i <= 100; ++i) {
        cx[i] = site.x_m + r * std::cos(2 * M_PI * i / 100.0);
        cy[i] = site.y_m + r * std::sin(2 * M_PI * i / 100.0);
    }
    pls.line(101, cx.data(), cy.data());
    pls.width(1.0);
}

void WriteRaster(const LandingRaster& raster, const std::string& title, const std::string& label,
                 const std::optional<LandingSiteMark>& site, const std::filesystem::path& png,
                 const std::optional<std::pair<double, double>>& colour_range = std::nullopt,
                 const RasterSegments& segments = {}) {
    if (raster.rows <= 0 || raster.cols <= 0 ||
        raster.values.size() !=
            static_cast<std::size_t>(raster.rows) * static_cast<std::size_t>(raster.cols)) {
        throw Error(png.string() + ": an empty or inconsistent raster to draw");
    }
    const auto [lo, hi] = colour_range ? *colour_range : ColourRange(raster.values);
    // PLplot indexes data[x][y]; unknown cells fall below the drawn range and show the grey fill.
    std::vector<PLFLT> cells(raster.values.size());
    std::vector<PLFLT*> columns(static_cast<std::size_t>(raster.cols));
    for (int c = 0; c < raster.cols; ++c) {
        columns[c] = cells.data() + static_cast<std::size_t>(c) * raster.rows;
        for (int r = 0; r < raster.rows; ++r) {
            const double v = raster.values[static_cast<std::size_t>(r) * raster.cols + c];
            columns[c][r] = std::isfinite(v) ? std::clamp(v, lo, hi) : lo - 1.0 - (hi - lo);
        }
    }
    const Extent e = RasterExtent(raster);
    PlplotCanvas canvas(png, kWidthPx, kHeightPx);
    plstream& pls = canvas.Stream();
    SetViridis(pls);
    SetColours(pls);
    pls.adv(0);
    MapViewport(pls, e);
    pls.col0(kGrey);
    std::array<PLFLT, 4> bx = {e.x0, e.x1, e.x1, e.x0}, by = {e.y0, e.y0, e.y1, e.y1};
    pls.fill(4, bx.data(), by.data());
    // imagefr maps [lo, hi] onto the colour map whatever the data's own range (plimage would
    // stretch it over the unknown cells' stand-in value too).
    pls.imagefr(columns.data(), raster.cols, raster.rows, e.x0, e.x1, e.y0, e.y1, lo, hi, lo, hi,
                nullptr, nullptr);
    if (site) MarkSite(pls, *site);
    pls.col0(kWhite);
    for (const auto& l : segments.kept) pls.join(l[0], l[1], l[2], l[3]);
    pls.col0(kRed);
    for (const auto& l : segments.rejected) pls.join(l[0], l[1], l[2], l[3]);
    canvas.Foreground();
    pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pls.lab("x (m)", "y (m)", title.c_str());
    ColourBar(pls, lo, hi, label);
}

void WriteInput3d(const LandingPanels& panels, const std::filesystem::path& png) {
    const Extent e = RasterExtent(panels.elevation_m);
    const auto [zlo, zhi] = ColourRange(panels.elevation_m.values);
    // The box reaches the highest point (a plume or a pole matters here), colours stop at zhi.
    double ztop = zhi;
    for (const Eigen::Vector3d& p : panels.points_w) ztop = std::max(ztop, p.z());
    const double z0 = zlo - 0.05, z1 = std::min(ztop, zlo + 5.0) + 0.05;
    PlplotCanvas canvas(png, kWidthPx, kHeightPx);
    plstream& pls = canvas.Stream();
    SetViridis(pls);
    pls.adv(0);
    pls.vpor(0.0, 1.0, 0.0, 0.92);
    pls.wind(-1.0, 1.0, -0.9, 1.1);
    const double span = std::max(e.x1 - e.x0, e.y1 - e.y0);
    const double base_x = std::max(0.5, 1.2 * (e.x1 - e.x0) / span),
                 base_y = std::max(0.5, 1.2 * (e.y1 - e.y0) / span);
    pls.w3d(base_x, base_y, 0.6, e.x0, e.x1, e.y0, e.y1, z0, z1, 35.0, -50.0);
    canvas.Foreground();
    pls.box3("bnstu", "x (m)", 0.0, 0, "bnstu", "y (m)", 0.0, 0, "bnstuv", "z (m)", 0.0, 0);
    // Points in 16 height bands, each in its colour of the map.
    constexpr int kBands = 16;
    const std::size_t step = std::max<std::size_t>(1, panels.points_w.size() / 60000);
    std::array<std::vector<PLFLT>, kBands> xs, ys, zs;
    for (std::size_t i = 0; i < panels.points_w.size(); i += step) {
        const Eigen::Vector3d& p = panels.points_w[i];
        const double f = std::clamp((p.z() - zlo) / (zhi - zlo), 0.0, 1.0);
        const int band = std::min(kBands - 1, static_cast<int>(f * kBands));
        xs[band].push_back(p.x()), ys[band].push_back(p.y()),
            zs[band].push_back(std::clamp(p.z(), z0, z1));
    }
    for (int b = 0; b < kBands; ++b) {
        if (xs[b].empty()) continue;
        pls.col1((b + 0.5) / kBands);
        pls.poin3(static_cast<PLINT>(xs[b].size()), xs[b].data(), ys[b].data(), zs[b].data(), 1);
    }
    canvas.Foreground();
    pls.mtex("t", 1.0, 0.5, 0.5, (panels.title + ": a. input map 3-D").c_str());
}

}  // namespace

std::pair<double, double> RasterColourRange(const LandingRaster& raster) {
    return ColourRange(raster.values);
}

void WriteRasterFigure(const LandingRaster& raster, const std::string& title,
                       const std::string& label, const std::filesystem::path& png,
                       const std::pair<double, double>& colour_range,
                       const RasterSegments& segments) {
    WriteRaster(raster, title, label, std::nullopt, png, colour_range, segments);
}

LandingPanelFiles WriteLandingPanels(const LandingPanels& panels,
                                     const std::filesystem::path& out_dir) {
    LandingPanelFiles files;
    const std::string& t = panels.title;
    WriteInput3d(panels, out_dir / files.input_3d);
    WriteRaster(panels.elevation_m, t + ": b. input map overhead", "elevation (m)", std::nullopt,
                out_dir / files.overhead);
    WriteRaster(
        panels.elevation_m,
        t + (panels.site ? ": c. output map, landing site" : ": c. output map, no site fits"),
        "elevation (m)", panels.site, out_dir / files.output);
    WriteRaster(panels.slope_cost, t + ": d. slope cost", "slope cost (1 = limit)", panels.site,
                out_dir / files.slope_cost);
    WriteRaster(panels.roughness_cost, t + ": e. roughness cost", "roughness cost (1 = limit)",
                panels.site, out_dir / files.roughness_cost);
    WriteRaster(panels.total_cost, t + ": f. total cost", "total cost", panels.site,
                out_dir / files.total_cost);
    return files;
}

void WriteScanProfileFigure(const ScanProfile& profile, const std::filesystem::path& png) {
    if (profile.s_m.empty() || profile.s_m.size() != profile.z_m.size() ||
        profile.above_ground.size() != profile.s_m.size()) {
        throw Error(png.string() + ": a scan without returns to draw");
    }
    double s0 = *std::min_element(profile.s_m.begin(), profile.s_m.end());
    double s1 = *std::max_element(profile.s_m.begin(), profile.s_m.end());
    s0 = std::min(s0, -profile.half_width_m) - 0.2, s1 = std::max(s1, profile.half_width_m) + 0.2;
    double z0 = *std::min_element(profile.z_m.begin(), profile.z_m.end()) - 0.2;
    double z1 =
        std::max(*std::max_element(profile.z_m.begin(), profile.z_m.end()), profile.sensor_z_m) +
        0.2;
    PlplotCanvas canvas(png, kWidthPx, 560);
    plstream& pls = canvas.Stream();
    SetColours(pls);
    pls.adv(0);
    pls.vpor(0.1, 0.95, 0.12, 0.88);
    pls.wind(s1, s0, z0, z1);  // looking along the track: the sensor's left (+s) on the left
    pls.col0(kLightGreen);
    std::array<PLFLT, 4> bx = {-profile.half_width_m, profile.half_width_m, profile.half_width_m,
                               -profile.half_width_m};
    std::array<PLFLT, 4> by = {z0, z0, z1, z1};
    if (profile.flat) pls.fill(4, bx.data(), by.data());
    std::vector<PLFLT> gs, gz, os, oz;
    for (std::size_t i = 0; i < profile.s_m.size(); ++i) {
        (profile.above_ground[i] ? os : gs).push_back(profile.s_m[i]);
        (profile.above_ground[i] ? oz : gz).push_back(profile.z_m[i]);
    }
    pls.col0(kGreen);
    if (!gs.empty()) pls.poin(static_cast<PLINT>(gs.size()), gs.data(), gz.data(), 17);
    pls.col0(kRed);
    if (!os.empty()) pls.poin(static_cast<PLINT>(os.size()), os.data(), oz.data(), 17);
    canvas.Foreground();
    pls.lsty(2);
    std::array<PLFLT, 2> lx = {s0, s1}, lz = {profile.line_a * s0 + profile.line_b,
                                              profile.line_a * s1 + profile.line_b};
    pls.line(2, lx.data(), lz.data());
    pls.lsty(1);
    std::array<PLFLT, 1> ax = {0.0}, az = {profile.sensor_z_m};
    pls.poin(1, ax.data(), az.data(), 7);
    pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pls.lab(
        "across the scan, + = sensor's left (m)", "height (m)",
        (profile.title + (profile.flat ? ": flat beneath (green)" : ": not flat beneath")).c_str());
}

void WriteFlatnessStripFigure(const FlatnessStrip& strip, const std::filesystem::path& png) {
    if (strip.along_m.empty() || strip.along_m.size() != strip.flat.size()) {
        throw Error(png.string() + ": no scans to draw");
    }
    double a0 = *std::min_element(strip.along_m.begin(), strip.along_m.end());
    double a1 = *std::max_element(strip.along_m.begin(), strip.along_m.end());
    if (a1 - a0 < 0.1) a0 -= 0.05, a1 += 0.05;
    PlplotCanvas canvas(png, kWidthPx, 300);
    plstream& pls = canvas.Stream();
    SetColours(pls);
    pls.adv(0);
    pls.vpor(0.08, 0.97, 0.25, 0.8);
    pls.wind(a0, a1, 0.0, static_cast<double>(strip.along_m.size()));
    for (std::size_t i = 0; i < strip.along_m.size(); ++i) {
        pls.col0(strip.flat[i] ? kGreen : kRed);
        std::array<PLFLT, 2> x = {strip.along_m[i], strip.along_m[i]},
                             y = {double(i), double(i + 1)};
        pls.line(2, x.data(), y.data());
    }
    canvas.Foreground();
    pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
    pls.lab("carriage x (m)", "scan",
            (strip.title + ": green = flat beneath the aircraft").c_str());
}

}  // namespace sistr::reports
