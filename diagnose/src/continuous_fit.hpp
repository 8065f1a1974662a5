#pragma once
// Minimising a negative log likelihood over a few continuous parameters with Ceres
// (GradientProblemSolver, L-BFGS, central-difference gradients), and the standard errors from the
// curvature at the optimum (the inverse of the observed information).
#include <functional>
#include <span>
#include <vector>

namespace sistr::diagnose {

struct ContinuousFit {
    std::vector<double> x;
    double nll = 0.0;
    std::vector<double> stderr_;  // NaN when the curvature is not positive
};

// Minimises nll(x) from x0; `step` is each parameter's natural scale (the search works in
// units of it). `information_scale` multiplies the curvature for the standard errors (the full
// data's size over the size of the subset nll sums).
ContinuousFit FitContinuous(const std::function<double(std::span<const double>)>& nll,
                            std::vector<double> x0, const std::vector<double>& step,
                            double information_scale = 1.0);

// Golden-section search of a 1-D function on [lo, hi].
double MinimiseOnInterval(const std::function<double(double)>& f, double lo, double hi,
                          int iterations = 40);

}  // namespace sistr::diagnose
