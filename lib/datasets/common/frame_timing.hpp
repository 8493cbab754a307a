#pragma once
// Putting streams of timestamps together into frames: TUM's associate.py rule, batching samples into the
// frames they precede, nearest messages within a tolerance, and the frame plan of independently timed
// sensors (ROS bags, extracted folders; --sync-hz). Rules: docs/datasets.md.
#include "datasets/common/convert.hpp"

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace slamfuse::datasets {

/// TUM associate.py: every pair (a, b) with |a - (b + offset)| < max_difference is a candidate; candidates
/// are taken in order of increasing difference (ties by a, then b), each stamp used at most once; the
/// result is sorted by a. Returns index pairs into `first` and `second` (both in ns).
std::vector<std::pair<std::size_t, std::size_t>> associate(const std::vector<std::int64_t>& first,
                                                           const std::vector<std::int64_t>& second,
                                                           std::int64_t max_difference_ns,
                                                           std::int64_t offset_ns = 0);

/// Samples (IMU, ground-truth poses) batched into the frames they precede: frame k gets the samples
/// with frames[k-1] < stamp <= frames[k] (frame 0 also everything before it). Returns bounds of size
/// frames + 2: samples [bounds[k], bounds[k+1]) belong to frame k, and [bounds[n], bounds[n+1]) come after
/// the last frame. Both lists must be sorted.
std::vector<std::size_t> batch_bounds(const std::vector<std::int64_t>& samples,
                                      const std::vector<std::int64_t>& frames);

/// Warns "N `what` after the last frame are left out" when batch_bounds put samples after it.
void warn_after_last_frame(const std::vector<std::size_t>& bounds, const std::string& what,
                           ConvertReport& report);

/// For each tick, the index of the nearest stamp with |stamp - tick| <= tolerance, or -1 (ties: the
/// earlier stamp). Both lists sorted.
std::vector<long> nearest_within(const std::vector<std::int64_t>& stamps,
                                 const std::vector<std::int64_t>& ticks, std::int64_t tolerance_ns);

/// Messages per second of sorted stamps (0 for fewer than two).
double rate_of(const std::vector<std::int64_t>& stamps);

/// Frame times, and for each data sensor the (sorted) message of each frame, or -1.
struct FramePlan {
    std::vector<std::int64_t> ticks;
    std::vector<std::vector<long>> pick;
    double rate_hz = 0;
};

/// `stamps[i]`: sorted stamps of data sensor i; the first sets the frames unless `sync_hz` > 0 (then
/// frames every 1 / sync_hz s over the span all cover, each sensor's nearest message within half a
/// period). Throws DatasetError (naming `source`) when no frame results.
FramePlan plan_frames(const std::vector<std::vector<std::int64_t>>& stamps, double sync_hz,
                      const std::string& source, ConvertReport& report);

} // namespace slamfuse::datasets
