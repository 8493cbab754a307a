#pragma once
// Summary statistics of a list of errors, as evo reports them.
#include <cstddef>
#include <vector>

namespace slamfuse::eval {

/// rmse = sqrt(sse / n), sse = sum e^2, mean, median (mean of the two middle values when n is even),
/// std = population standard deviation sqrt(sum (e - mean)^2 / n), min, max. All NaN when n = 0.
struct Statistics {
    double rmse, mean, median, std, min, max, sse;
    std::size_t n = 0;
};

Statistics statistics(std::vector<double> values);

/// The p-th percentile (0..100) by linear interpolation between closest ranks (numpy's default).
double percentile(std::vector<double> values, double p);

} // namespace slamfuse::eval
