#include "diagnose/diagnose.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamfuse::diagnose {

namespace {

bool any_finite(const std::vector<double>& v) {
    return std::any_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
}

double magnitude(double r) {
    return std::isfinite(r) ? std::abs(r) : -1;
}

// Against a 0/1 series (lost), the standard measure is the point-biserial correlation, which is
// Pearson's r: how far apart the metric's means on lost and posed frames lie, relative to its spread.
// Spearman's rho there only counts how well the ranks separate: every perfectly separating metric gets
// the same rho, and ties (a metric stuck at 0 on the lost frames) nudge it up.
struct Ranking {
    bool binary = false;
    double primary(const LaggedCorrelation& c) const { return magnitude(binary ? c.pearson : c.spearman); }
    double secondary(const LaggedCorrelation& c) const { return magnitude(binary ? c.spearman : c.pearson); }
};

LaggedCorrelation best_of(const std::vector<LaggedCorrelation>& lags, Ranking by) {
    LaggedCorrelation best{0, 0, kNaN, kNaN};
    for (const LaggedCorrelation& c : lags) {
        const double s = by.primary(c), b = by.primary(best);
        const double ps = by.secondary(c), pb = by.secondary(best);
        if (s > b + 1e-12 ||
            (std::abs(s - b) <= 1e-12 &&
             (ps > pb + 1e-12 || (std::abs(ps - pb) <= 1e-12 && std::abs(c.lag) < std::abs(best.lag)))))
            best = c;
    }
    return best;
}

std::vector<std::string> ranked(const std::vector<MetricCorrelation>& all, const std::string& error,
                                bool perturbations) {
    const Ranking by{error == "lost"};
    std::vector<const MetricCorrelation*> chosen;
    for (const MetricCorrelation& c : all)
        if (c.error == error && (c.metric.rfind("perturbed_", 0) == 0) == perturbations &&
            std::isfinite(c.best.spearman))
            chosen.push_back(&c);
    std::stable_sort(chosen.begin(), chosen.end(),
                     [&](const auto* a, const auto* b) { return by.primary(a->best) > by.primary(b->best); });
    std::vector<std::string> names;
    for (const auto* c : chosen)
        names.push_back(c->metric);
    return names;
}

} // namespace

Diagnosis diagnose(const RunData& run, const Config& config) {
    Diagnosis d;
    d.frames = frames_of_interest(run, config);
    d.windows = make_windows(run, d.frames, config);
    const std::vector<std::string> metrics = metric_names(run);
    if (config.error != "auto" && config.error != "lost" && config.error != "ape" && config.error != "rpe")
        throw std::invalid_argument("the error to rank against is auto, lost, rpe or ape, not " +
                                    config.error);
    for (const std::string error : {"lost", "rpe", "ape"}) {
        const std::vector<double> e = series(run, error);
        if (!any_finite(e)) continue;
        if (error == "lost" && std::find(e.begin(), e.end(), 1.0) == e.end()) continue; // never lost
        if (d.primary_error.empty() && (config.error == "auto" || config.error == error))
            d.primary_error = error;
        for (const std::string& m : metrics) {
            MetricCorrelation c{error, m, lagged_correlations(e, series(run, m), config.max_lag), {}};
            c.best = best_of(c.lags, Ranking{error == "lost"});
            d.correlations.push_back(std::move(c));
        }
    }
    d.ranked_inputs = ranked(d.correlations, d.primary_error, false);
    d.ranked_perturbations = ranked(d.correlations, d.primary_error, true);
    // The windows say what happened at each failure; the correlation over the whole run goes beside it.
    if (!d.windows.empty()) d.headline = d.windows.front().headline;
    if (!d.ranked_inputs.empty())
        d.correlation_headline =
            "most correlated with " + d.primary_error + " over the run: " + d.ranked_inputs.front();
    return d;
}

} // namespace slamfuse::diagnose
