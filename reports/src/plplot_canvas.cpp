#include "plplot_canvas.hpp"

#include <array>

#include "sistr/core/error.hpp"

namespace sistr::reports {
namespace {
struct Rgb {
    int r, g, b;
};
// Colour-blind-safe series colours (Okabe and Ito).
constexpr std::array<Rgb, 6> kPalette = {Rgb{0, 114, 178},   Rgb{213, 94, 0},  Rgb{0, 158, 115},
                                         Rgb{204, 121, 167}, Rgb{230, 159, 0}, Rgb{86, 180, 233}};
}  // namespace

PlplotCanvas::PlplotCanvas(const std::filesystem::path& png, int width_px, int height_px)
    : stream_(std::make_unique<plstream>()) {
    stream_->sdev("pngcairo");
    stream_->sfnam(png.c_str());
    stream_->spage(0, 0, width_px, height_px, 0, 0);
    stream_->scolbg(255, 255, 255);
    stream_->scol0(kForeground, 0, 0, 0);
    for (std::size_t i = 0; i < kPalette.size(); ++i) {
        stream_->scol0(static_cast<PLINT>(i + 1), kPalette[i].r, kPalette[i].g, kPalette[i].b);
    }
    stream_->init();
    Foreground();
}

PlplotCanvas::~PlplotCanvas() = default;  // plstream's destructor ends the plot and closes the file

void PlplotCanvas::Series(int i) {
    stream_->col0(static_cast<PLINT>(1 + i % static_cast<int>(kPalette.size())));
}

void SetViridis(plstream& pls) {
    std::array<PLFLT, 5> pos = {0.0, 0.25, 0.5, 0.75, 1.0};
    std::array<PLFLT, 5> r = {68 / 255.0, 59 / 255.0, 33 / 255.0, 94 / 255.0, 253 / 255.0};
    std::array<PLFLT, 5> g = {1 / 255.0, 82 / 255.0, 145 / 255.0, 201 / 255.0, 231 / 255.0};
    std::array<PLFLT, 5> b = {84 / 255.0, 139 / 255.0, 140 / 255.0, 98 / 255.0, 37 / 255.0};
    pls.scmap1n(256);
    pls.scmap1l(true, 5, pos.data(), r.data(), g.data(), b.data(), nullptr);
}

PlplotGrid::PlplotGrid(int nx, int ny, PLFLT fill)
    : cells(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny), fill) {
    for (int x = 0; x < nx; ++x)
        columns.push_back(cells.data() +
                          static_cast<std::size_t>(x) * static_cast<std::size_t>(ny));
}

}  // namespace sistr::reports
