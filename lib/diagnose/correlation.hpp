#pragma once
// Correlation of the error with an input metric, at small lags.
#include <cstddef>
#include <string>
#include <vector>

namespace slamfuse::diagnose {

/// Pearson r = sum (x - mx)(y - my) / sqrt(sum (x - mx)^2 sum (y - my)^2); NaN when n < 3 or either
/// series is constant.
double pearson(const std::vector<double>& x, const std::vector<double>& y);
/// Ranks from 1, ties given the mean of the ranks they span.
std::vector<double> ranks(const std::vector<double>& x);
/// Spearman rho: Pearson r of the ranks.
double spearman(const std::vector<double>& x, const std::vector<double>& y);

struct LaggedCorrelation {
    int lag = 0;       // the metric is taken `lag` frames before the error (negative: after)
    std::size_t n = 0; // pairs where both values are finite
    double pearson = 0, spearman = 0;
};

/// For each lag in [-max_lag, max_lag]: the pairs (error[i], metric[i - lag]) over the indices where
/// both exist and are finite (NaN marks a missing value).
std::vector<LaggedCorrelation> lagged_correlations(const std::vector<double>& error,
                                                   const std::vector<double>& metric, int max_lag);

} // namespace slamfuse::diagnose
