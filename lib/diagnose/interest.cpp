// Frames of interest: thresholds, sudden rises against a running baseline, and algorithm events.
#include "diagnose/diagnose.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

namespace slamfuse::diagnose {

namespace {

double median(std::vector<double> v) {
    const std::size_t h = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + static_cast<long>(h), v.end());
    const double upper = v[h];
    if (v.size() % 2 == 1) return upper;
    return (*std::max_element(v.begin(), v.begin() + static_cast<long>(h)) + upper) / 2;
}

/// Fixed scores of the events that mark trouble (others are not frames of interest).
double event_score(const std::string& kind) {
    if (kind == "crashed" || kind == "timeout" || kind == "error") return 100;
    if (kind == "tracking-lost") return 50;
    if (kind == "relocalised" || kind == "restarted") return 10;
    return 0;
}

/// Distance the estimate moved since the previous frame with an estimate (NaN where unknown).
std::vector<double> estimate_steps(const RunData& run) {
    std::vector<double> steps(run.frames.size(), kNaN);
    const std::array<double, 3>* previous = nullptr;
    for (std::size_t i = 0; i < run.frames.size(); ++i) {
        const auto& est = run.frames[i].est;
        if (!est) continue;
        if (previous)
            steps[i] = std::hypot((*est)[0] - (*previous)[0], (*est)[1] - (*previous)[1],
                                  (*est)[2] - (*previous)[2]);
        previous = &*est;
    }
    return steps;
}

} // namespace

std::vector<double> spike_scores(const std::vector<double>& values, const Config& c,
                                 std::vector<double>* baselines) {
    std::vector<double> scores(values.size(), 0.0);
    if (baselines) baselines->assign(values.size(), kNaN);
    std::deque<double> history;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double v = values[i];
        if (!std::isfinite(v)) continue;
        if (history.size() >= std::max<std::size_t>(c.spike_min_history, 1)) {
            const std::vector<double> h(history.begin(), history.end());
            const double m = median(h);
            std::vector<double> dev;
            for (double x : h)
                dev.push_back(std::abs(x - m));
            const double spread =
                std::max({1.4826 * median(dev), c.spike_rel_floor * std::abs(m), c.spike_abs_floor});
            const double rise = v - m;
            if (rise > c.spike_k * spread) scores[i] = rise / (c.spike_k * spread);
            if (baselines) (*baselines)[i] = m;
        }
        history.push_back(v);
        if (history.size() > c.spike_baseline) history.pop_front();
    }
    return scores;
}

std::vector<double> series(const RunData& run, const std::string& name) {
    std::vector<double> v;
    v.reserve(run.frames.size());
    bool started = false;
    for (const FrameData& f : run.frames) {
        started = started || f.est.has_value();
        if (name == "lost")
            v.push_back(f.est ? 0.0 : started ? 1.0 : kNaN);
        else if (name == "ape")
            v.push_back(f.ape);
        else if (name == "rpe")
            v.push_back(f.rpe);
        else if (name == "compute_ms")
            v.push_back(f.compute_ms);
        else {
            const auto it = f.inputs.find(name);
            v.push_back(it == f.inputs.end() ? kNaN : it->second);
        }
    }
    return v;
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> lost_runs(const RunData& run) {
    const std::vector<double> lost = series(run, "lost");
    std::vector<std::pair<std::uint64_t, std::uint64_t>> runs;
    for (std::size_t i = 0; i < lost.size(); ++i) {
        if (lost[i] != 1) continue;
        const std::uint64_t f = run.frames[i].frame;
        if (i > 0 && lost[i - 1] == 1)
            runs.back().second = f;
        else
            runs.emplace_back(f, f);
    }
    return runs;
}

std::vector<FrameOfInterest> frames_of_interest(const RunData& run, const Config& c) {
    std::map<std::uint64_t, FrameOfInterest> found;
    const auto add = [&](std::uint64_t frame, std::int64_t stamp, Reason r) {
        FrameOfInterest& f = found[frame];
        f.frame = frame;
        f.stamp_ns = stamp;
        f.score = std::max(f.score, r.score);
        f.reasons.push_back(std::move(r));
    };
    const auto threshold = [&](const std::string& kind, const std::vector<double>& values,
                               const std::optional<double>& limit, double unit) {
        if (!limit) return;
        for (std::size_t i = 0; i < values.size(); ++i)
            if (std::isfinite(values[i]) && values[i] * unit > *limit)
                add(run.frames[i].frame, run.frames[i].stamp_ns,
                    {kind, values[i] * unit, *limit, "", *limit > 0 ? values[i] * unit / *limit : 1e9});
    };
    const std::vector<double> rpe = series(run, "rpe"), steps = estimate_steps(run);
    threshold("ape", series(run, "ape"), c.ape, 1);
    threshold("rpe", rpe, c.rpe, 1);
    threshold("time", series(run, "compute_ms"), c.time_s, 1e-3);
    threshold("jump", steps, c.jump, 1);
    const auto spikes = [&](const std::string& kind, const std::vector<double>& values) {
        std::vector<double> base;
        const std::vector<double> s = spike_scores(values, c, &base);
        for (std::size_t i = 0; i < s.size(); ++i)
            if (s[i] > 0)
                add(run.frames[i].frame, run.frames[i].stamp_ns, {kind, values[i], base[i], "", s[i]});
    };
    spikes("rpe-spike", rpe);
    spikes("jump-spike", steps);
    for (const EventData& e : run.events)
        if (const double s = event_score(e.kind); s > 0)
            add(e.frame, e.stamp_ns,
                {"event", kNaN, kNaN, e.kind + (e.message.empty() ? "" : ": " + e.message), s});

    std::vector<FrameOfInterest> out;
    for (auto& [frame, f] : found) {
        std::stable_sort(f.reasons.begin(), f.reasons.end(),
                         [](const Reason& a, const Reason& b) { return a.score > b.score; });
        out.push_back(std::move(f));
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const FrameOfInterest& a, const FrameOfInterest& b) { return a.score > b.score; });
    return out;
}

} // namespace slamfuse::diagnose
