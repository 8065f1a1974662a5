// The encoders' motion between two times against their noise (encoder_motion.hpp).
#include "encoder_motion.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace sistr::diagnose {

EncoderMotion::EncoderMotion(const GantrySeries& g, const NominalModel& nominal, double window_s)
    : g_(g), half_window_s_(0.5 * window_s) {
    for (int a = 0; a < kAxisCount; ++a) {
        const std::vector<double>& enc = g.enc[static_cast<std::size_t>(a)];
        std::vector<double>& sum = prefix_[static_cast<std::size_t>(a)];
        sum.assign(enc.size() + 1, 0.0);
        for (std::size_t i = 0; i < enc.size(); ++i) sum[i + 1] = sum[i] + enc[i];
        sd_[static_cast<std::size_t>(a)] = a < 3 ? nominal.encoder_sd_m : nominal.encoder_sd_rad;
    }
}

double EncoderMotion::Sigmas(double t0, double t1) const {
    const auto window = [&](double t) {
        const auto lo = std::lower_bound(g_.t.begin(), g_.t.end(), t - half_window_s_);
        const auto hi = std::upper_bound(g_.t.begin(), g_.t.end(), t + half_window_s_);
        return std::pair<std::size_t, std::size_t>(lo - g_.t.begin(), hi - g_.t.begin());
    };
    const auto [i0, j0] = window(t0);
    const auto [i1, j1] = window(t1);
    if (j0 <= i0 || j1 <= i1) return 0.0;
    const auto n0 = static_cast<double>(j0 - i0), n1 = static_cast<double>(j1 - i1);
    const auto shared = static_cast<double>(
        std::max<std::ptrdiff_t>(0, static_cast<std::ptrdiff_t>(std::min(j0, j1)) -
                                        static_cast<std::ptrdiff_t>(std::max(i0, i1))));
    // var(mean0 - mean1) / sd^2 for independent samples, those in both windows cancelling.
    const double variance = 1.0 / n0 + 1.0 / n1 - 2.0 * shared / (n0 * n1);
    if (variance <= 0.0) return 0.0;
    double largest = 0.0;
    for (std::size_t a = 0; a < static_cast<std::size_t>(kAxisCount); ++a) {
        if (prefix_[a].size() != g_.t.size() + 1) continue;  // an axis the recording lacks
        const double mean0 = (prefix_[a][j0] - prefix_[a][i0]) / n0;
        const double mean1 = (prefix_[a][j1] - prefix_[a][i1]) / n1;
        const double sd = std::max(sd_[a], 1e-12) * std::sqrt(variance);
        largest = std::max(largest, std::abs(mean1 - mean0) / sd);
    }
    return largest;
}

}  // namespace sistr::diagnose
