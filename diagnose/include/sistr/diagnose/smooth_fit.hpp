#pragma once
// How much of a residual's variance a smooth function of one variable explains (spec 6.1's
// `explained_fraction`), and that function. Candidates: binned means (equal-count bins, at least
// SmoothFitOptions::min_per_bin samples in each half), cubic regression splines (knots at
// quantiles) and, for a periodic variable (beams), Fourier series whose period is searched. Each
// is fitted on one half of the samples and scored on the other (two-fold cross-validation, both
// ways): a function that fits noise predicts the held-out half no better than its mean, so white
// noise gives a fraction near 0 whatever the number of parameters. The candidate that predicts
// best is the one kept, refitted on all the samples.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace sistr::diagnose {

enum class SmoothBasis { kNone, kBinnedMeans, kCubicSpline, kFourier };

struct SmoothFitOptions {
    bool periodic = false;  // try Fourier series too (a pattern repeating across the beams)
    int min_per_bin = 20;   // fewest samples per bin and half for the binned means
};

// The function kept: g(x) of the basis on the samples' x domain.
struct SmoothFunction {
    SmoothBasis basis = SmoothBasis::kNone;  // kNone: no function (too few samples, constant x)
    int size = 0;                            // parameters, the constant included
    double explained_fraction = 0.0;         // held out, clamped to [0, 1]
    double x_lo = 0.0, x_hi = 0.0;
    std::vector<double> bin_edges;  // binned means: the bins' upper ends (the last: +inf)
    std::vector<double> knots;      // spline: interior knots, in x
    double period = 0.0;            // Fourier, in x
    int harmonics = 0;
    std::vector<double> coefficients;

    double operator()(double x) const;
    // What was fitted, in words: "Fourier series in beam, period 20.0, 1 harmonic".
    std::string Form(std::string_view variable) const;
};

// `fold` (0 or 1 per sample) says which half a sample is in; samples that share noise (the beams
// of one scan) belong in the same half. Non-finite x or y are left out.
SmoothFunction FitSmooth(std::span<const double> x, std::span<const double> y,
                         std::span<const std::uint8_t> fold, const SmoothFitOptions& options);

}  // namespace sistr::diagnose
