#include "continuous_fit.hpp"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace sistr::diagnose {
namespace {

// The solver's own settings: they decide how exactly an optimum is found, never whether an
// effect is named (that is the nominal model file's diagnose section), so they stay here.
constexpr double kDifferenceStep = 1e-3;  // in units of each parameter's step
// The ray-cast likelihoods are step-like at the difference step's scale (each beam that crosses
// an edge jumps), so their gradients are noisy and the Wolfe search's curvature test keeps
// failing: past five trials the step it ends with is no better (c17's mount fits: 400-700
// evaluations with Ceres' default of 20, 220-340 with 5; all 33 catalogue cases still pass).
constexpr int kLineSearchTrials = 5;
// An iteration that lowers the full data's NLL by less than this ends the fit: a BIC change of
// 1, a hundredth of the smallest effect reported (diagnose.min_delta_bic, -100 built in).
constexpr double kNllTolerance = 0.5;

// The likelihood in scaled coordinates u (x = x0 + step * u), its gradient by central differences.
class ScaledNll final : public ceres::FirstOrderFunction {
  public:
    ScaledNll(const std::function<double(std::span<const double>)>& f,
              const std::vector<double>& x0, const std::vector<double>& step)
        : f_(f), x0_(x0), step_(step) {}

    double At(const double* u) const {
        std::vector<double> x(x0_.size());
        for (std::size_t i = 0; i < x.size(); ++i) x[i] = x0_[i] + step_[i] * u[i];
        const double v = f_(x);
        return std::isfinite(v) ? v : std::numeric_limits<double>::max() / 4;
    }

    bool Evaluate(const double* u, double* cost, double* gradient) const override {
        cost[0] = At(u);
        if (gradient != nullptr) {
            std::vector<double> w(u, u + NumParameters());
            for (int i = 0; i < NumParameters(); ++i) {
                w[i] = u[i] + kDifferenceStep;
                const double plus = At(w.data());
                w[i] = u[i] - kDifferenceStep;
                const double minus = At(w.data());
                w[i] = u[i];
                gradient[i] = (plus - minus) / (2 * kDifferenceStep);
            }
        }
        return std::isfinite(cost[0]);
    }
    int NumParameters() const override { return static_cast<int>(x0_.size()); }

  private:
    const std::function<double(std::span<const double>)>& f_;
    std::vector<double> x0_, step_;
};

}  // namespace

ContinuousFit FitContinuous(const std::function<double(std::span<const double>)>& nll,
                            std::vector<double> x0, const std::vector<double>& step,
                            double information_scale) {
    const int n = static_cast<int>(x0.size());
    auto* function = new ScaledNll(nll, x0, step);
    ceres::GradientProblem problem(function);  // takes ownership
    std::vector<double> u(x0.size(), 0.0);
    const double nll0 = function->At(u.data());
    ceres::GradientProblemSolver::Options options;
    options.max_num_iterations = 20;
    options.max_num_line_search_step_size_iterations = kLineSearchTrials;
    // Ceres' tolerance is relative to the cost: the absolute one above, in the subset's units
    // (and never coarser than a thousandth of the cost, for a likelihood of few samples).
    options.function_tolerance =
        std::min(1e-3, kNllTolerance / (information_scale * std::max(std::abs(nll0), 1.0)));
    options.gradient_tolerance = 1e-8;
    options.logging_type = ceres::SILENT;
    ceres::GradientProblemSolver::Summary summary;
    ceres::Solve(options, problem, u.data(), &summary);

    ContinuousFit fit;
    fit.x.resize(x0.size());
    for (int i = 0; i < n; ++i) fit.x[i] = x0[i] + step[i] * u[i];
    fit.nll = function->At(u.data());
    // Observed information: the Hessian of the NLL by central differences, in scaled units.
    const double h = 0.05;
    Eigen::MatrixXd H(n, n);
    std::vector<double> w = u;
    auto at = [&](int i, double di, int j, double dj) {
        if (i == j && di == -dj) return fit.nll;  // the centre: the diagonal's middle term, twice
        w = u;
        w[i] += di;
        w[j] += dj;
        return function->At(w.data());
    };
    for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) {
            const double v =
                (at(i, h, j, h) - at(i, h, j, -h) - at(i, -h, j, h) + at(i, -h, j, -h)) /
                (4 * h * h);
            H(i, j) = H(j, i) = v * information_scale;
        }
    }
    fit.stderr_.assign(x0.size(), std::numeric_limits<double>::quiet_NaN());
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(H);
    if (eigen.info() == Eigen::Success && eigen.eigenvalues().minCoeff() > 0) {
        const Eigen::MatrixXd covariance = H.inverse();
        for (int i = 0; i < n; ++i) fit.stderr_[i] = step[i] * std::sqrt(covariance(i, i));
    }
    return fit;
}

double MinimiseOnInterval(const std::function<double(double)>& f, double lo, double hi,
                          int iterations) {
    const double g = (std::sqrt(5.0) - 1) / 2;
    double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < iterations; ++i) {
        if (fc < fd) {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    return fc < fd ? c : d;
}

}  // namespace sistr::diagnose
