// What each input metric did at a failure's onset, the perturbations that began with it, and the headline.
//
// For a metric x, the onset frame o, B = the frames [o - m, o - 1] and A = [o, o + k - 1] (m, k =
// Config::onset_before, onset_after):
//   spread(S) = max(std(x over S), floor * std(x over the run)),   onset z = (mean_A x - mean_B x) /
//   spread(B)
// (population standard deviations; the floor keeps a metric that was flat before from dividing by ~0).
// The metric moved at frame f (`moved`, relative to o) when f is the first frame of [o - m, o + k - 1] from
// which every frame to o + k - 1 lies beyond mean_B x +- threshold * spread(B) on the side of the change:
// a lasting shift, not one noisy frame (a frame of B itself can lie at most sqrt(m - 1) spreads from
// mean_B, so with m = 10 and threshold 3 a shift is found from the onset on). A perturbation whose run of
// perturbed frames began in [max(window first, o - m), o] is a suspect.
#include "diagnose/diagnose.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace slamfuse::diagnose {

namespace {

using Values = std::map<std::uint64_t, double>; // finite values by frame

struct MeanStd {
    double mean = kNaN, std = kNaN;
    std::size_t n = 0;
};

MeanStd mean_std(const Values& v, std::uint64_t first, std::uint64_t last) {
    MeanStd m;
    double sum = 0, ss = 0;
    for (auto it = v.lower_bound(first); it != v.end() && it->first <= last; ++it, ++m.n)
        sum += it->second;
    if (m.n == 0) return m;
    m.mean = sum / static_cast<double>(m.n);
    for (auto it = v.lower_bound(first); it != v.end() && it->first <= last; ++it)
        ss += (it->second - m.mean) * (it->second - m.mean);
    m.std = std::sqrt(ss / static_cast<double>(m.n));
    return m;
}

constexpr std::size_t kMinBefore = 3; // frames a spread before needs

std::uint64_t minus(std::uint64_t a, std::size_t b) {
    return a - std::min<std::uint64_t>(a, b);
}

/// The first frame f in [o - m, o + k - 1] from which every frame to o + k - 1 lies more than
/// threshold x spread from the mean before the onset, on the side of the change; relative to o.
std::optional<std::int64_t> first_moved(const Values& v, std::uint64_t o, const MeanStd& before,
                                        double spread, double change, const Config& c) {
    const std::uint64_t last = o + std::max<std::size_t>(c.onset_after, 1) - 1;
    std::optional<std::int64_t> moved;
    for (auto it = v.lower_bound(minus(o, c.onset_before)); it != v.end() && it->first <= last; ++it) {
        const double deviation = (it->second - before.mean) * (change < 0 ? -1 : 1);
        if (deviation <= c.onset_threshold * spread)
            moved.reset();
        else if (!moved)
            moved = static_cast<std::int64_t>(it->first) - static_cast<std::int64_t>(o);
    }
    return moved;
}

Values values_of(const RunData& run, const std::string& name) {
    Values v;
    for (const FrameData& f : run.frames)
        if (const auto it = f.inputs.find(name); it != f.inputs.end() && std::isfinite(it->second))
            v[f.frame] = it->second;
    return v;
}

/// The entries of a frame's ";"-joined perturbation descriptions that are of `kind`, ", "-joined.
std::string described(const std::string& all, const std::string& kind) {
    std::string out;
    std::size_t at = 0;
    while (at <= all.size()) {
        const std::size_t end = std::min(all.find(';', at), all.size());
        const std::string entry = all.substr(at, end - at);
        if (entry.rfind(kind + "(", 0) == 0 && out.find(entry) == std::string::npos)
            out += (out.empty() ? "" : ", ") + entry;
        at = end + 1;
    }
    return out.empty() ? kind : out;
}

std::vector<Suspect> suspects(const RunData& run, const Window& w, const Config& c) {
    const std::string prefix = "perturbed_";
    const std::uint64_t from = std::max(w.first, minus(w.onset, c.onset_before));
    std::vector<Suspect> out;
    for (const std::string& name : metric_names(run)) {
        if (name.rfind(prefix, 0) != 0) continue;
        bool previous = false;
        for (const FrameData& f : run.frames) {
            const auto it = f.inputs.find(name);
            const bool on = it != f.inputs.end() && it->second == 1;
            if (on && !previous && f.frame >= from && f.frame <= w.onset) {
                const std::string kind = name.substr(prefix.size());
                out.push_back({kind, described(f.perturbation, kind), f.frame});
            }
            previous = on;
        }
    }
    std::stable_sort(out.begin(), out.end(),
                     [](const Suspect& a, const Suspect& b) { return a.first > b.first; });
    return out;
}

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

} // namespace

std::string metric_acted_on(const std::string& kind) {
    if (kind == "brightness" || kind == "contrast") return kind;
    if (kind == "blur") return "sharpness";
    return "";
}

void onset_changes(const RunData& run, Window& w, const Config& c) {
    w.onset = w.frames.front().frame;
    for (const FrameOfInterest& f : w.frames)
        w.onset = std::min(w.onset, f.frame);
    w.suspects = suspects(run, w, c);
    const std::uint64_t before_first = minus(w.onset, c.onset_before);
    const std::uint64_t after_last = w.onset + std::max<std::size_t>(c.onset_after, 1) - 1;
    for (MetricChange& m : w.changes) {
        const Values v = values_of(run, m.metric);
        const double floor = c.onset_spread_floor * mean_std(v, 0, UINT64_MAX).std;
        for (const Suspect& s : w.suspects)
            m.suspect_target =
                m.suspect_target || m.metric == "perturbed_" + s.kind || m.metric == metric_acted_on(s.kind);
        if (w.onset == 0) continue;
        const MeanStd before = mean_std(v, before_first, w.onset - 1),
                      after = mean_std(v, w.onset, after_last);
        if (before.n < kMinBefore || after.n == 0) continue;
        m.onset_before_mean = before.mean;
        m.onset_after_mean = after.mean;
        m.onset_spread = std::max(before.std, floor);
        const double change = after.mean - before.mean;
        m.onset_z = m.onset_spread > 0 ? change / m.onset_spread
                    : change == 0      ? 0
                                       : std::copysign(INFINITY, change);
        if (change != 0) m.moved = first_moved(v, w.onset, before, m.onset_spread, change, c);
    }
    // The run of lost frames (no pose once posing had begun) from the first lost frame at or after the onset.
    for (const auto& [first, last] : lost_runs(run)) {
        if (last < w.onset) continue;
        if (std::max(first, w.onset) <= w.last) w.lost_first = std::max(first, w.onset), w.lost_last = last;
        break;
    }
    rank_causes(w);
    std::string subject;
    if (w.lost_first)
        subject = *w.lost_first == *w.lost_last
                      ? std::string("frame ") + std::to_string(*w.lost_first) + " lost"
                      : std::string("frames ") + std::to_string(*w.lost_first) + "-" +
                            std::to_string(*w.lost_last) + " lost";
    else
        subject = std::string("frame ") + std::to_string(w.onset);
    w.headline =
        subject + ": " + (w.causes.empty() ? "no input metric moved at the onset" : w.causes.front().text);
}

void rank_causes(Window& w) {
    const auto level = [](const MetricChange& m) {
        return m.suspect_target ? (m.metric.rfind("perturbed_", 0) == 0 ? 0 : 1) : 2;
    };
    const auto magnitude = [](double v) { return std::isnan(v) ? -1.0 : std::abs(v); };
    std::stable_sort(w.changes.begin(), w.changes.end(), [&](const MetricChange& a, const MetricChange& b) {
        if (a.moved.has_value() != b.moved.has_value()) return a.moved.has_value();
        if (a.moved && *a.moved != *b.moved) return *a.moved < *b.moved;
        if (level(a) != level(b)) return level(a) < level(b);
        if (magnitude(a.onset_z) != magnitude(b.onset_z)) return magnitude(a.onset_z) > magnitude(b.onset_z);
        return magnitude(a.z) > magnitude(b.z);
    });
    w.causes.clear();
    for (const Suspect& s : w.suspects)
        w.causes.push_back({"perturbation", s.description, s.first, kNaN,
                            s.description + " began at frame " + std::to_string(s.first)});
    for (const MetricChange& m : w.changes) {
        if (!m.moved || m.metric.rfind("perturbed_", 0) == 0) continue;
        const std::uint64_t at = static_cast<std::uint64_t>(static_cast<std::int64_t>(w.onset) + *m.moved);
        w.causes.push_back({"metric", m.metric, at, m.onset_z,
                            m.metric + (m.onset_z < 0 ? " fell" : " rose") + " at frame " +
                                std::to_string(at) + std::string(" (onset z ") + number(m.onset_z) + ")"});
    }
}

} // namespace slamfuse::diagnose
