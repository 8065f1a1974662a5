#pragma once
// Order statistics of a sample, each by one stated rule, so that the analyses which share a rule
// share one implementation (and their numbers stay what they were). Every function takes the
// sample by value (it is partially reordered) and needs at least one value.
#include <span>
#include <vector>

namespace sistr {

// The element at index n / 2 of the sorted sample: the middle one for an odd count, the upper of
// the two middle ones for an even count (no averaging, so the result is always a sample value).
double Median(std::vector<double> values);

// The element at index floor(q (n - 1)) of the sorted sample, q in [0, 1]: the lower of the two
// neighbours of the linearly interpolated quantile (0 the least value, 1 the largest).
double LowerQuantile(std::vector<double> values, double q);

// The nearest-rank percentile, p in (0, 1]: the element at index ceil(p n) - 1 of the sorted
// sample (at most n - 1), the smallest value with at least p of the sample at or below it.
double NearestRankPercentile(std::vector<double> values, double p);

// The median by the textbook rule: the middle value for an odd count, the mean of the two middle
// values for an even one. Reorders `values` in place (a span, so that a long array's
// consecutive groups need no copies: the landing grid's cells).
double MidpointMedianInPlace(std::span<double> values);

// Pearson's product-moment correlation of the pairs (x[i], y[i]), in [-1, 1]; 0 when either has
// no spread. Needs x and y of one size, at least two pairs.
double PearsonCorrelation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace sistr
