#include "datasets/common/frame_timing.hpp"

#include "datasets/common/errors.hpp"
#include "geometry/trajectory.hpp"

#include <algorithm>
#include <numeric>
#include <tuple>

namespace slamfuse::datasets {

std::vector<std::pair<std::size_t, std::size_t>> associate(const std::vector<std::int64_t>& first,
                                                           const std::vector<std::int64_t>& second,
                                                           std::int64_t max_difference_ns,
                                                           std::int64_t offset_ns) {
    // Candidates as (difference, a, b); both lists are sorted, so a window over `second` suffices.
    std::vector<std::tuple<std::int64_t, std::int64_t, std::int64_t, std::size_t, std::size_t>> candidates;
    std::size_t lo = 0;
    for (std::size_t i = 0; i < first.size(); ++i) {
        while (lo < second.size() && second[lo] + offset_ns <= first[i] - max_difference_ns)
            ++lo;
        for (std::size_t j = lo; j < second.size() && second[j] + offset_ns < first[i] + max_difference_ns;
             ++j) {
            const std::int64_t d = first[i] - (second[j] + offset_ns);
            const std::int64_t ad = d < 0 ? -d : d;
            if (ad < max_difference_ns) candidates.emplace_back(ad, first[i], second[j], i, j);
        }
    }
    std::sort(candidates.begin(), candidates.end());
    std::vector<bool> used_a(first.size()), used_b(second.size());
    std::vector<std::pair<std::size_t, std::size_t>> matches;
    for (const auto& [d, a, b, i, j] : candidates) {
        if (used_a[i] || used_b[j]) continue;
        used_a[i] = used_b[j] = true;
        matches.emplace_back(i, j);
    }
    std::sort(matches.begin(), matches.end());
    return matches;
}

std::vector<std::size_t> batch_bounds(const std::vector<std::int64_t>& samples,
                                      const std::vector<std::int64_t>& frames) {
    std::vector<std::size_t> bounds(frames.size() + 2, 0);
    std::size_t s = 0;
    for (std::size_t k = 0; k < frames.size(); ++k) {
        bounds[k] = s;
        while (s < samples.size() && samples[s] <= frames[k])
            ++s;
    }
    bounds[frames.size()] = s;
    bounds[frames.size() + 1] = samples.size();
    return bounds;
}

std::vector<long> nearest_within(const std::vector<std::int64_t>& stamps,
                                 const std::vector<std::int64_t>& ticks, std::int64_t tolerance_ns) {
    std::vector<long> out(ticks.size(), -1);
    for (std::size_t k = 0; k < ticks.size(); ++k) {
        const auto it = std::lower_bound(stamps.begin(), stamps.end(), ticks[k]);
        long best = -1;
        std::int64_t best_d = tolerance_ns + 1;
        if (it != stamps.begin() && ticks[k] - *(it - 1) < best_d)
            best = long(it - stamps.begin()) - 1, best_d = ticks[k] - *(it - 1);
        if (it != stamps.end() && *it - ticks[k] < best_d) best = long(it - stamps.begin());
        out[k] = best;
    }
    return out;
}

void warn_after_last_frame(const std::vector<std::size_t>& b, const std::string& what,
                           ConvertReport& report) {
    const std::size_t n = b.size() - 2;
    if (b[n + 1] > b[n])
        report.warnings.push_back(std::to_string(b[n + 1] - b[n]) + " " + what +
                                  " after the last frame are left out");
}

double rate_of(const std::vector<std::int64_t>& stamps) {
    if (stamps.size() < 2 || stamps.back() == stamps.front()) return 0;
    return double(stamps.size() - 1) / geometry::to_seconds(stamps.back() - stamps.front());
}

FramePlan plan_frames(const std::vector<std::vector<std::int64_t>>& data, double sync_hz,
                      const std::string& source, ConvertReport& report) {
    FramePlan plan;
    plan.pick.resize(data.size());
    if (sync_hz > 0) {
        const auto step = std::int64_t(1e9 / sync_hz + 0.5);
        std::int64_t start = data[0].front(), end = data[0].back();
        for (const auto& s : data)
            start = std::max(start, s.front()), end = std::min(end, s.back());
        std::vector<std::int64_t> ticks;
        for (std::int64_t t = start; t <= end; t += step)
            ticks.push_back(t);
        std::vector<std::vector<long>> pick(data.size());
        for (std::size_t i = 0; i < data.size(); ++i)
            pick[i] = nearest_within(data[i], ticks, step / 2);
        for (std::size_t k = 0; k < ticks.size(); ++k) {
            bool any = false;
            for (const auto& p : pick)
                any = any || p[k] >= 0;
            if (!any) continue;
            plan.ticks.push_back(ticks[k]);
            for (std::size_t i = 0; i < data.size(); ++i)
                plan.pick[i].push_back(pick[i][k]);
        }
        if (plan.ticks.size() < ticks.size())
            report.warnings.push_back(std::to_string(ticks.size() - plan.ticks.size()) +
                                      " frames at --sync-hz have no message within half a period; left out");
        plan.rate_hz = sync_hz;
    } else {
        plan.ticks = data[0];
        plan.pick[0].resize(plan.ticks.size());
        std::iota(plan.pick[0].begin(), plan.pick[0].end(), 0L);
        plan.rate_hz = rate_of(plan.ticks);
        const auto half = plan.rate_hz > 0 ? std::int64_t(0.5e9 / plan.rate_hz) : std::int64_t(50'000'000);
        for (std::size_t i = 1; i < data.size(); ++i)
            plan.pick[i] = nearest_within(data[i], plan.ticks, half);
    }
    if (plan.ticks.empty())
        throw DatasetError(source + ": the data sensors do not overlap in time; no frame to write");
    return plan;
}

} // namespace slamfuse::datasets
