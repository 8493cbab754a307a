#include "datasets/common/frame_timing.hpp"

#include "datasets/common/text.hpp"

#include <algorithm>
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

void require_increasing(const std::vector<std::int64_t>& stamps, const std::string& path) {
    for (std::size_t i = 1; i < stamps.size(); ++i)
        if (stamps[i] <= stamps[i - 1])
            throw DatasetError(path + ": timestamps do not increase at entry " + std::to_string(i + 1));
}

} // namespace slamfuse::datasets
