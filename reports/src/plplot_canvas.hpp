#pragma once
// A PLplot PNG canvas (pngcairo driver) with the project's look: white background, black axes
// and text, and a palette of distinguishable series colours.
#include <plplot/plstream.h>

#include <filesystem>
#include <memory>
#include <vector>

namespace sistr::reports {

// Units the figures draw in: cm for ranges, mm and mrad for gantry residuals.
inline constexpr double kCmPerM = 100.0;
inline constexpr double kMilli = 1000.0;

class PlplotCanvas {
  public:
    PlplotCanvas(const std::filesystem::path& png, int width_px, int height_px);
    ~PlplotCanvas();  // finishes the file
    PlplotCanvas(const PlplotCanvas&) = delete;
    PlplotCanvas& operator=(const PlplotCanvas&) = delete;

    plstream& Stream() { return *stream_; }
    void Foreground() { stream_->col0(kForeground); }
    // Colour of series i (cycles through the palette).
    void Series(int i);

  private:
    static constexpr int kForeground = 15;
    std::unique_ptr<plstream> stream_;
};

// Viridis at five stops as PLplot's colour map 1: perceptually uniform and readable in grey and
// by colour-blind readers.
void SetViridis(plstream& pls);

// A matrix PLplot indexes as data[x][y], every cell `fill` to begin with.
struct PlplotGrid {
    std::vector<PLFLT> cells;
    std::vector<PLFLT*> columns;
    PlplotGrid(int nx, int ny, PLFLT fill = 0.0);
    PLFLT& At(int x, int y) { return columns[static_cast<std::size_t>(x)][y]; }
};

}  // namespace sistr::reports
