#pragma once
// The characterisation of Fig. 6 as a deterministic function of the smoke configuration: the
// same unit normals (drawn once from the seed) drive every evaluation.
#include <vector>

#include "sistr/sensor/calibration_fig6.hpp"

namespace sistr::sensor {

class Fig6MonteCarlo {
  public:
    explicit Fig6MonteCarlo(const Fig6CalibrationOptions& options);
    Fig6Prediction Predict(const SmokeObscurantConfig& config) const;

  private:
    Fig6CalibrationOptions options_;
    std::size_t cells_per_beam_;
    std::vector<double> unit_normals_;  // beams x cells
};

}  // namespace sistr::sensor
