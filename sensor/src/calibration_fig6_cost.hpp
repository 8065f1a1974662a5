#pragma once
// Residuals of the Fig. 6 smoke statistics, each in units of the paper's standard error over
// n = 500 samples (se(mean) = s / sqrt(n), se(sd) = s / sqrt(2 (n - 1))):
//
//   r_mean = (mean_model(r2, sigma) - 96.5 cm) / (3.63 cm / sqrt(500))
//   r_sd   = (sd_model(r2, sigma)   - 3.63 cm) / (3.63 cm / sqrt(998))
//
// The model is a common-random-numbers Monte Carlo (no Jets through it), so operator() is
// written for doubles and Create() wraps it in central numeric differentiation.
#include <ceres/ceres.h>

#include <cmath>

#include "calibration_fig6_model.hpp"

namespace sistr::sensor {

class Fig6SmokeMomentsResidual {
  public:
    Fig6SmokeMomentsResidual(const Fig6MonteCarlo* model, SmokeObscurantConfig base,
                             Fig6Statistics targets)
        : model_(model), base_(base), targets_(targets) {}

    bool operator()(const double* const overlap_full_range_m, const double* const log_sd,
                    double* residuals) const {
        SmokeObscurantConfig config = base_;
        config.power.overlap_full_range_m = overlap_full_range_m[0];
        config.fluctuation.log_sd = log_sd[0];
        const Fig6Prediction p = model_->Predict(config);
        const double n = static_cast<double>(targets_.samples);
        residuals[0] =
            (p.smoke_mean_m - targets_.smoke_mean_m) / (targets_.smoke_sd_m / std::sqrt(n));
        residuals[1] = (p.smoke_sd_m - targets_.smoke_sd_m) /
                       (targets_.smoke_sd_m / std::sqrt(2.0 * (n - 1.0)));
        return true;
    }

    static ceres::CostFunction* Create(const Fig6MonteCarlo* model, SmokeObscurantConfig base,
                                       Fig6Statistics targets) {
        ceres::NumericDiffOptions numeric;
        numeric.relative_step_size = 1e-4;
        return new ceres::NumericDiffCostFunction<Fig6SmokeMomentsResidual, ceres::CENTRAL, 2, 1,
                                                  1>(
            new Fig6SmokeMomentsResidual(model, base, targets), ceres::TAKE_OWNERSHIP, 2, numeric);
    }

  private:
    const Fig6MonteCarlo* model_;
    SmokeObscurantConfig base_;
    Fig6Statistics targets_;
};

}  // namespace sistr::sensor
