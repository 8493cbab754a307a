#pragma once
// Which frames a rule selects, resolved against the stream: ids and id ranges directly, time ranges from
// the stream's first data stamp, random windows drawn from the seed over the stream's duration.
#include "fuzz/config.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

namespace slamfuse::stream {
class Reader;
}

namespace slamfuse::fuzz {

/// The frames of every sensor (from a pass over the record headers), needed for random windows and
/// ramps. Times are stream stamps in ns.
struct StreamIndex {
    std::int64_t first_ns = 0; // stamp of the first data record in stream order: time 0 of time ranges
    std::int64_t last_ns = 0;  // the latest stamp of any data record
    std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::int64_t>>>
        frames; // sensor -> (id, stamp)
};
/// Reads every remaining record of `reader` (headers only are used).
StreamIndex build_index(stream::Reader& reader);

struct Window {
    double start_s, end_s;
};
/// Non-overlapping windows of `duration_s` covering floor(fraction T / duration) x duration of [0, T]:
/// n sorted uniform gaps, each window placed after the gaps before it.
std::vector<Window> draw_windows(const RandomWindows& spec, double sequence_s, std::uint64_t seed);

/// A selector bound to one stream. Needs the index only for random windows.
class Selection {
  public:
    Selection(const FrameSelector& selector, std::uint64_t seed, const StreamIndex* index);
    /// `time_s`: seconds since the stream's first data record.
    bool selects(std::uint64_t frame_id, double time_s) const;
    const std::vector<Window>& windows() const { return windows_; }

  private:
    FrameSelector selector_;
    std::vector<Window> windows_;
};

} // namespace slamfuse::fuzz
