#include "progress_display.hpp"

#include <unistd.h>

#include <algorithm>
#include <string>

namespace sistr::cli {
namespace {

std::string MinutesSeconds(double seconds) {
    const int s = static_cast<int>(seconds + 0.5);
    char text[32];
    std::snprintf(text, sizeof(text), "%d:%02d", s / 60, s % 60);
    return text;
}

}  // namespace

ProgressDisplay::ProgressDisplay(std::FILE* out)
    : out_(out), terminal_(::isatty(::fileno(out)) == 1) {}

void ProgressDisplay::Update(double done_s, double total_s) {
    const double fraction = total_s > 0.0 ? std::clamp(done_s / total_s, 0.0, 1.0) : 1.0;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!terminal_) {
        const int decile = static_cast<int>(fraction * 10.0);
        if (decile == last_decile_) return;
        last_decile_ = decile;
        std::fprintf(out_, "progress: %3d %% (%.1f of %.1f s of run time, elapsed %s)\n",
                     decile * 10, done_s, total_s, MinutesSeconds(elapsed).c_str());
        std::fflush(out_);
        return;
    }
    if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && fraction < 1.0) return;
    last_draw_ = now;
    drawn_ = true;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                            std::string(static_cast<std::size_t>(kWidth - filled), ' ');
    const double eta = fraction > 0.0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
    std::fprintf(out_, "\r[%s] %3.0f %%  %.1f/%.1f s  elapsed %s  ETA %s ", bar.c_str(),
                 fraction * 100.0, done_s, total_s, MinutesSeconds(elapsed).c_str(),
                 MinutesSeconds(eta).c_str());
    std::fflush(out_);
}

void ProgressDisplay::Finish() {
    if (terminal_ && drawn_) std::fprintf(out_, "\n");
    std::fflush(out_);
}

}  // namespace sistr::cli
