#pragma once
// Order statistics of a sample, each by one stated rule, so that the analyses which share a rule
// share one implementation (and their numbers stay what they were). Every function takes the
// sample by value (it is partially reordered) and needs at least one value.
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

}  // namespace sistr
