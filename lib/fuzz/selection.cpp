#include "fuzz/selection.hpp"

#include "fuzz/rng.hpp"
#include "stream/reader.hpp"

#include <algorithm>
#include <cmath>

namespace slamfuse::fuzz {

StreamIndex build_index(stream::Reader& reader) {
    StreamIndex index;
    bool first = true;
    while (const stream::Record* r = reader.next()) {
        if (!stream::is_sensor_data(r->header.type)) continue;
        const auto& h = r->header;
        if (first) index.first_ns = index.last_ns = h.stamp_ns;
        first = false;
        index.last_ns = std::max(index.last_ns, h.stamp_ns);
        index.frames[h.sensor_id].emplace_back(h.frame_id, h.stamp_ns);
    }
    return index;
}

std::vector<Window> draw_windows(const RandomWindows& spec, double sequence_s, std::uint64_t seed) {
    const auto n = static_cast<std::size_t>(std::floor(spec.fraction * sequence_s / spec.duration_s + 1e-9));
    const double free_s = sequence_s - static_cast<double>(n) * spec.duration_s;
    Rng rng(seed);
    std::vector<double> gaps(n);
    for (double& g : gaps)
        g = rng.uniform(0, std::max(0.0, free_s));
    std::sort(gaps.begin(), gaps.end());
    std::vector<Window> windows;
    for (std::size_t i = 0; i < n; ++i) {
        const double start = gaps[i] + static_cast<double>(i) * spec.duration_s;
        windows.push_back({start, start + spec.duration_s});
    }
    return windows;
}

Selection::Selection(const FrameSelector& selector, std::uint64_t seed, const StreamIndex* index)
    : selector_(selector) {
    if (selector.random_windows && index)
        windows_ = draw_windows(*selector.random_windows,
                                static_cast<double>(index->last_ns - index->first_ns) * 1e-9, seed);
}

bool Selection::selects(std::uint64_t frame_id, double time_s) const {
    if (selector_.all()) return true;
    for (auto id : selector_.ids)
        if (id == frame_id) return true;
    for (const auto& r : selector_.id_ranges)
        if (frame_id >= r.first && frame_id <= r.last) return true;
    for (const auto& t : selector_.time_ranges)
        if (time_s >= t.start_s && time_s < t.end_s) return true;
    if (selector_.every && frame_id % *selector_.every == *selector_.every_offset) return true;
    for (const auto& w : windows_)
        if (time_s >= w.start_s && time_s < w.end_s) return true;
    return false;
}

} // namespace slamfuse::fuzz
