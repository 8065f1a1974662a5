#pragma once
// The carriage's recent poses on the run's clock, for placing a scan: the logger lags the control
// loop (on the accelerated clock by up to seconds), so the newest frame is not where a scan was
// taken. Kept thinned to one frame per kSpacingS and at most kSpanS long.
#include <algorithm>
#include <deque>

#include "sistr/console/console_frame.hpp"

namespace sistr::console {

class PoseHistory {
  public:
    void Add(const ConsoleFrame& frame) {
        if (!frames_.empty() && frame.sample.t < frames_.back().sample.t + kSpacingS) return;
        frames_.push_back(frame);
        while (frames_.back().sample.t - frames_.front().sample.t > kSpanS) frames_.pop_front();
    }

    // The encoder pose of the frame nearest `t_s`; false when there is none yet.
    bool EncoderAt(double t_s, Pose& out) const {
        if (frames_.empty()) return false;
        auto after =
            std::lower_bound(frames_.begin(), frames_.end(), t_s,
                             [](const ConsoleFrame& f, double t) { return f.sample.t < t; });
        if (after == frames_.end()) {
            --after;
        } else if (after != frames_.begin() &&
                   t_s - std::prev(after)->sample.t < after->sample.t - t_s) {
            --after;
        }
        out = after->sample.encoder;
        return true;
    }

  private:
    static constexpr double kSpacingS = 0.005;  // the LMS200's sweep takes 13.3 ms
    static constexpr double kSpanS = 30.0;
    std::deque<ConsoleFrame> frames_;
};

}  // namespace sistr::console
