// Spec 6.1's explained fraction (smooth_fit.hpp) against patterns whose share of the variance is
// known: a periodic error across the beams that a straight line cannot see (Pearson r ~ 0), a
// range error growing with the square of the range, and white noise, which no function of any
// variable may claim. Seeded; each expected share from the pattern's variance over the total.
#include "sistr/diagnose/smooth_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "sistr/core/statistics.hpp"

namespace sistr::diagnose {
namespace {

// Samples as a region gives them: 400 scans of beams 0-180, alternate scans in each half.
struct Samples {
    std::vector<double> beam, range_m, time_s, y;
    std::vector<std::uint8_t> fold;
};

template <class Residual>
Samples Region(Residual residual, double noise_sd, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> noise(0.0, noise_sd);
    std::uniform_real_distribution<double> range(1.0, 8.0);
    Samples s;
    for (int scan = 0; scan < 400; ++scan) {
        for (int beam = 0; beam <= 180; beam += 3) {
            const double r = range(rng);
            s.beam.push_back(beam);
            s.range_m.push_back(r);
            s.time_s.push_back(0.0133 * scan);
            s.y.push_back(residual(beam, r) + noise(rng));
            s.fold.push_back(static_cast<std::uint8_t>(scan % 2));
        }
    }
    return s;
}

SmoothFitOptions Periodic() {
    SmoothFitOptions o;
    o.periodic = true;
    return o;
}

TEST(SmoothFit, APeriodicPatternAcrossTheBeamsIsFoundWherePearsonSeesNothing) {
    // 1 cm amplitude, 20-beam period, 2 mm noise: the pattern holds 0.5e-4 / (0.5e-4 + 0.4e-5)
    // = 0.926 of the variance.
    const Samples s = Region(
        [](double beam, double) { return 0.01 * std::sin(2 * M_PI * beam / 20.0); }, 0.002, 1);
    EXPECT_LT(std::abs(PearsonCorrelation(s.beam, s.y)), 0.1);
    const SmoothFunction g = FitSmooth(s.beam, s.y, s.fold, Periodic());
    EXPECT_GT(g.explained_fraction, 0.8) << g.Form("beam");
    EXPECT_NEAR(g.explained_fraction, 0.926, 0.02) << g.Form("beam");
    EXPECT_NEAR(g(5.0), 0.01, 0.001) << g.Form("beam");  // the crest
    EXPECT_NEAR(g(15.0), -0.01, 0.001) << g.Form("beam");
    // Not a function of range.
    EXPECT_LT(FitSmooth(s.range_m, s.y, s.fold, {}).explained_fraction, 0.02);
}

TEST(SmoothFit, TheFourierPeriodIsFoundAndNamedInTheForm) {
    const Samples s = Region(
        [](double beam, double) { return 0.01 * std::cos(2 * M_PI * beam / 37.0); }, 0.002, 2);
    const SmoothFunction g = FitSmooth(s.beam, s.y, s.fold, Periodic());
    ASSERT_EQ(g.basis, SmoothBasis::kFourier) << g.Form("beam");
    EXPECT_NEAR(g.period, 37.0, 0.2);
    EXPECT_EQ(g.Form("beam").rfind("Fourier series in beam, period 37", 0), 0u) << g.Form("beam");
}

TEST(SmoothFit, ARangeErrorGrowingWithTheSquareOfTheRangeIsFoundOnRange) {
    // 1 mm/m^2: over ranges uniform in 1-8 m its variance is 1e-6 * Var(r^2), Var(r^2) = E r^4 -
    // (E r^2)^2 = (8^5 - 1) / 35 - ((8^3 - 1) / 21)^2 = 344 m^4, against 11.1 mm of noise: 0.736.
    const Samples s = Region([](double, double r) { return 0.001 * r * r; }, 0.0111, 3);
    const double var_pattern = 1e-6 * (std::pow(8.0, 5) - 1.0) / 5.0 / 7.0 -
                               std::pow(1e-3 * (std::pow(8.0, 3) - 1.0) / 3.0 / 7.0, 2);
    const double expected = var_pattern / (var_pattern + 0.0111 * 0.0111);
    const SmoothFunction g = FitSmooth(s.range_m, s.y, s.fold, {});
    EXPECT_NEAR(g.explained_fraction, expected, 0.02) << g.Form("range_m");
    EXPECT_GT(g.explained_fraction, 0.5);
    EXPECT_NEAR(g(4.0), 0.016, 0.002) << g.Form("range_m");
    EXPECT_LT(FitSmooth(s.beam, s.y, s.fold, Periodic()).explained_fraction, 0.02);
}

TEST(SmoothFit, WhiteNoiseIsExplainedByNoVariable) {
    for (unsigned seed = 10; seed < 15; ++seed) {
        const Samples s = Region([](double, double) { return 0.0; }, 0.0111, seed);
        EXPECT_LT(FitSmooth(s.beam, s.y, s.fold, Periodic()).explained_fraction, 0.05) << seed;
        EXPECT_LT(FitSmooth(s.range_m, s.y, s.fold, {}).explained_fraction, 0.05) << seed;
        EXPECT_LT(FitSmooth(s.time_s, s.y, s.fold, {}).explained_fraction, 0.05) << seed;
    }
}

TEST(SmoothFit, AConstantVariableOrTooFewSamplesExplainNothing) {
    const std::vector<double> x(100, 3.0), y(100, 1.0);
    const std::vector<std::uint8_t> fold(100, 0);
    EXPECT_EQ(FitSmooth(x, y, fold, {}).basis, SmoothBasis::kNone);
    EXPECT_EQ(FitSmooth(x, y, fold, {}).explained_fraction, 0.0);
    const std::vector<double> few_x = {1, 2, 3, 4}, few_y = {1, 2, 1, 2};
    const std::vector<std::uint8_t> few_fold = {0, 1, 0, 1};
    EXPECT_EQ(FitSmooth(few_x, few_y, few_fold, {}).basis, SmoothBasis::kNone);
}

}  // namespace
}  // namespace sistr::diagnose
