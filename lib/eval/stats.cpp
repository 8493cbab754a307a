#include "eval/stats.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace slamfuse::eval {

Statistics statistics(std::vector<double> v) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Statistics s{nan, nan, nan, nan, nan, nan, nan, v.size()};
    if (v.empty()) return s;
    const double n = static_cast<double>(v.size());
    double sum = 0, sse = 0;
    for (double e : v)
        sum += e, sse += e * e;
    s.mean = sum / n;
    s.sse = sse;
    s.rmse = std::sqrt(sse / n);
    double var = 0;
    for (double e : v)
        var += (e - s.mean) * (e - s.mean);
    s.std = std::sqrt(var / n);
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    s.min = *lo;
    s.max = *hi;
    s.median = percentile(std::move(v), 50);
    return s;
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
    std::sort(v.begin(), v.end());
    const double rank = p / 100.0 * static_cast<double>(v.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(rank));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (rank - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

} // namespace slamfuse::eval
