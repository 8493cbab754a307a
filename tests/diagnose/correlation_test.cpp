// Correlations and spikes against values worked out by hand (the working is in the comments).
#include "diagnose/correlation.hpp"
#include "diagnose/diagnose.hpp"

#include <cmath>
#include <doctest/doctest.h>

using namespace slamfuse::diagnose;

TEST_CASE("diagnose correlation: Pearson and Spearman of small series") {
    // x - 3 = -2 -1 0 1 2, y - 3 = -1 -2 1 0 2: sxy = 2 + 2 + 0 + 0 + 4 = 8, sxx = syy = 10, r = 0.8.
    CHECK(pearson({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}) == doctest::Approx(0.8));
    CHECK(spearman({1, 2, 3, 4, 5}, {2, 1, 4, 3, 5}) == doctest::Approx(0.8));
    CHECK(pearson({1, 2, 3, 4, 5}, {10, 8, 6, 4, 2}) == doctest::Approx(-1));
    // Monotone but not linear: Spearman 1; Pearson of (1,2,3,4) with (1,8,27,64): sxy = 155.5 - ...
    // mx = 2.5, my = 25, sxy = (-1.5)(-24) + (-0.5)(-17) + 0.5(2) + 1.5(39) = 36 + 8.5 + 1 + 58.5 = 104,
    // sxx = 5, syy = 576 + 289 + 4 + 1521 = 2390, r = 104 / sqrt(11950) = 0.951369...
    CHECK(spearman({1, 2, 3, 4}, {1, 8, 27, 64}) == doctest::Approx(1));
    CHECK(pearson({1, 2, 3, 4}, {1, 8, 27, 64}) == doctest::Approx(104 / std::sqrt(11950.0)));
    // Constant series and too few pairs have no correlation.
    CHECK(std::isnan(pearson({1, 2, 3}, {4, 4, 4})));
    CHECK(std::isnan(pearson({1, 2}, {1, 2})));
}

TEST_CASE("diagnose correlation: ranks give ties their mean rank") {
    const auto r = ranks({10, 20, 20, 30, 5});
    CHECK(r == std::vector<double>{2, 3.5, 3.5, 5, 1});
}

TEST_CASE("diagnose correlation: lags pair error[i] with metric[i - lag]") {
    // error[i] = metric[i - 2]: at lag 2 the six pairs are equal (r = 1).
    const std::vector<double> m = {3, 1, 4, 1, 5, 9, 2, 6};
    const std::vector<double> e = {kNaN, kNaN, 3, 1, 4, 1, 5, 9};
    const auto lags = lagged_correlations(e, m, 3);
    REQUIRE(lags.size() == 7);
    CHECK(lags[5].lag == 2);
    CHECK(lags[5].n == 6);
    CHECK(lags[5].pearson == doctest::Approx(1));
    CHECK(lags[5].spearman == doctest::Approx(1));
    // Lag 0: pairs (3,4) (1,1) (4,5) (1,9) (5,2) (9,6): mx = 23/6, my = 27/6.
    double mx = 23.0 / 6, my = 27.0 / 6, sxy = 0, sxx = 0, syy = 0;
    const double xs[] = {3, 1, 4, 1, 5, 9}, ys[] = {4, 1, 5, 9, 2, 6};
    for (int i = 0; i < 6; ++i) {
        sxy += (xs[i] - mx) * (ys[i] - my);
        sxx += (xs[i] - mx) * (xs[i] - mx);
        syy += (ys[i] - my) * (ys[i] - my);
    }
    CHECK(lags[3].lag == 0);
    CHECK(lags[3].n == 6);
    CHECK(lags[3].pearson == doctest::Approx(sxy / std::sqrt(sxx * syy)));
}

TEST_CASE("diagnose spikes: a rise over the running median by k spreads") {
    Config c; // k 6, relative floor 0.5, history of at least 5
    // Six values of 1: median 1, MAD 0, spread = max(0, 0.5 * 1, 0.001) = 0.5; 10 rises 9 > 6 * 0.5: score 3.
    const auto s = spike_scores({1, 1, 1, 1, 1, 1, 10, 1}, c);
    CHECK(s[5] == 0);
    CHECK(s[6] == doctest::Approx(3));
    CHECK(s[7] == 0);
    // 3.9 rises 2.9 < 3: no spike; fewer than 5 values of history: never a spike.
    CHECK(spike_scores({1, 1, 1, 1, 1, 3.9}, c)[5] == 0);
    CHECK(spike_scores({1, 1, 1, 1, 100}, c)[4] == 0);
}
