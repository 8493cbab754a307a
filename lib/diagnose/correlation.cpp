#include "diagnose/correlation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace slamfuse::diagnose {

double pearson(const std::vector<double>& x, const std::vector<double>& y) {
    const std::size_t n = std::min(x.size(), y.size());
    if (n < 3) return std::numeric_limits<double>::quiet_NaN();
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < n; ++i) {
        mx += x[i];
        my += y[i];
    }
    mx /= static_cast<double>(n);
    my /= static_cast<double>(n);
    double sxy = 0, sxx = 0, syy = 0;
    for (std::size_t i = 0; i < n; ++i) {
        sxy += (x[i] - mx) * (y[i] - my);
        sxx += (x[i] - mx) * (x[i] - mx);
        syy += (y[i] - my) * (y[i] - my);
    }
    // A series equal to its mean to rounding is constant: no correlation is defined.
    const double tiny = 1e-24 * static_cast<double>(n);
    if (sxx <= tiny * (mx * mx + 1) || syy <= tiny * (my * my + 1))
        return std::numeric_limits<double>::quiet_NaN();
    return std::clamp(sxy / std::sqrt(sxx * syy), -1.0, 1.0);
}

std::vector<double> ranks(const std::vector<double>& x) {
    std::vector<std::size_t> order(x.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    std::vector<double> r(x.size());
    for (std::size_t i = 0; i < order.size();) {
        std::size_t j = i;
        while (j + 1 < order.size() && x[order[j + 1]] == x[order[i]])
            ++j;
        const double mean_rank = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
        for (std::size_t k = i; k <= j; ++k)
            r[order[k]] = mean_rank;
        i = j + 1;
    }
    return r;
}

double spearman(const std::vector<double>& x, const std::vector<double>& y) {
    return pearson(ranks(x), ranks(y));
}

std::vector<LaggedCorrelation> lagged_correlations(const std::vector<double>& error,
                                                   const std::vector<double>& metric, int max_lag) {
    std::vector<LaggedCorrelation> out;
    const long n = static_cast<long>(std::min(error.size(), metric.size()));
    for (int lag = -max_lag; lag <= max_lag; ++lag) {
        std::vector<double> e, m;
        for (long i = 0; i < n; ++i) {
            const long j = i - lag;
            if (j < 0 || j >= n) continue;
            if (!std::isfinite(error[i]) || !std::isfinite(metric[j])) continue;
            e.push_back(error[i]);
            m.push_back(metric[j]);
        }
        out.push_back({lag, e.size(), pearson(e, m), spearman(e, m)});
    }
    return out;
}

} // namespace slamfuse::diagnose
