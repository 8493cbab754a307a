#pragma once
// Putting streams of timestamps together: TUM's associate.py rule, and batching samples into frames.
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

/// For each tick, the index of the nearest stamp with |stamp - tick| <= tolerance, or -1 (ties: the
/// earlier stamp). Both lists sorted.
std::vector<long> nearest_within(const std::vector<std::int64_t>& stamps,
                                 const std::vector<std::int64_t>& ticks, std::int64_t tolerance_ns);

/// Throws DatasetError naming `path` unless stamps strictly increase.
void require_increasing(const std::vector<std::int64_t>& stamps, const std::string& path);

} // namespace slamfuse::datasets
