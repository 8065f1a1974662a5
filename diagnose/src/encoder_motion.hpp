#pragma once
// How far the carriage moved between two times, as its encoders can tell it from their noise
// (the pose latency's gate, identifiability.cpp).
#include <array>
#include <vector>

#include "gantry_model.hpp"
#include "sistr/diagnose/nominal_model.hpp"

namespace sistr::diagnose {

class EncoderMotion {
  public:
    // Each time's pose is the mean of the encoder samples within half of `window_s` of it.
    EncoderMotion(const GantrySeries& g, const NominalModel& nominal, double window_s);

    // The largest, over the axes, of |pose(t1) - pose(t0)| in sd of that difference under the
    // nominal encoder noise (samples both windows share cancel); 0 where a window is empty.
    double Sigmas(double t0, double t1) const;

  private:
    const GantrySeries& g_;
    std::array<std::vector<double>, kAxisCount> prefix_;  // prefix_[a][i]: sum of enc[a][0, i)
    std::array<double, kAxisCount> sd_{};
    double half_window_s_ = 0.0;
};

}  // namespace sistr::diagnose
