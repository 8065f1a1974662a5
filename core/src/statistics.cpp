#include "sistr/core/statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>

namespace sistr {
namespace {

double ElementOfSorted(std::vector<double>& values, std::size_t k) {
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

}  // namespace

double Median(std::vector<double> values) {
    assert(!values.empty());
    return ElementOfSorted(values, values.size() / 2);
}

double LowerQuantile(std::vector<double> values, double q) {
    assert(!values.empty() && q >= 0.0 && q <= 1.0);
    const auto k = static_cast<std::size_t>(q * static_cast<double>(values.size() - 1));
    return ElementOfSorted(values, k);
}

double NearestRankPercentile(std::vector<double> values, double p) {
    assert(!values.empty() && p > 0.0 && p <= 1.0);
    const double n = static_cast<double>(values.size());
    const std::size_t k =
        std::min(values.size() - 1, static_cast<std::size_t>(std::ceil(p * n)) - 1);
    return ElementOfSorted(values, k);
}

double MidpointMedianInPlace(std::span<double> values) {
    assert(!values.empty());
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    const double upper = *middle;
    if (values.size() % 2 != 0) return upper;
    return 0.5 * (upper + *std::max_element(values.begin(), middle));
}

double PearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y) {
    assert(x.size() == y.size() && x.size() >= 2);
    const double n = static_cast<double>(x.size());
    double mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= n;
    my /= n;
    double sxy = 0.0, sxx = 0.0, syy = 0.0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    return sxx > 0.0 && syy > 0.0 ? sxy / std::sqrt(sxx * syy) : 0.0;
}

}  // namespace sistr
