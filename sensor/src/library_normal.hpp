#pragma once
// Standard normal draws from a std::mt19937_64, draw for draw those of libstdc++'s
// std::normal_distribution<double>(0, 1): Marsaglia's polar method, one pair every two calls, on
// generate_canonical's [0, 1) doubles. Why not the library's own: its generate_canonical works
// out log2 of the engine's range with two long double logs on every call. GCC folds them; clang
// folds no long double libm call, and in the sanitizer build (clang) those logs were a fifth of a
// smoke simulation, which draws one normal a 1 cm cell. The same draws keep every recording the
// same for its seed. LibraryNormal.DrawsWhatStdNormalDistributionDraws holds it to the library.
#include <cmath>
#include <random>

namespace sistr::sensor {

class LibraryNormal {
  public:
    double operator()(std::mt19937_64& rng) {
        if (saved_available_) {
            saved_available_ = false;
            return saved_ * 1.0 + 0.0;  // the library's value * sd + mean (-0 becomes +0)
        }
        double x = 0.0, y = 0.0, r2 = 0.0;
        do {
            x = 2.0 * Canonical(rng) - 1.0;
            y = 2.0 * Canonical(rng) - 1.0;
            r2 = x * x + y * y;
        } while (r2 > 1.0 || r2 == 0.0);
        const double mult = std::sqrt(-2 * std::log(r2) / r2);
        saved_ = x * mult;
        saved_available_ = true;
        return y * mult * 1.0 + 0.0;
    }

  private:
    // generate_canonical<double, 53> on a 64-bit engine: one word over 2^64, kept below 1.
    static double Canonical(std::mt19937_64& rng) {
        const double u =
            static_cast<double>(rng() - std::mt19937_64::min()) / 18446744073709551616.0;
        return u >= 1.0 ? std::nextafter(1.0, 0.0) : u;
    }

    double saved_ = 0.0;
    bool saved_available_ = false;
};

}  // namespace sistr::sensor
