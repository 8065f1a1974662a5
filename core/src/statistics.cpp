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

}  // namespace sistr
