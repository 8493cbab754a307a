#pragma once
// An enriched stream with a known injected failure, as slam-fuzz | slam-run | slam-eval --emit-stream would
// write it, built by hand so that every value is known: frames 0..frames-1 at 10 Hz, a camera whose image
// is uniform except for a bright square, darkened (brightness delta -100) on frames [dark_first, dark_last];
// the estimate follows the ground truth except on frames [lost_first, dark_last], where it drifts by
// 0.2 m a frame (a tracking-lost event at lost_first, relocalised at dark_last + 1).
#include <cstdint>
#include <string>
#include <vector>

namespace slamfuse::test {

struct InjectedFailure {
    std::uint32_t frames = 60;
    std::uint32_t dark_first = 25, dark_last = 34, lost_first = 27;
    std::uint8_t light = 120, dark = 20; // image background before and after darkening
    bool metrics = true, ground_truth = true, images = true;
};

/// Per-frame values the stream carries (also written to the CSV).
struct KnownFrame {
    std::uint64_t frame;
    double time_s, ape, rpe, brightness, keypoints, compute_ms;
    bool dark;
};
std::vector<KnownFrame> known_frames(const InjectedFailure& spec);

/// Writes the stream to `path`.
void write_injected_stream(const std::string& path, const InjectedFailure& spec);
/// The same values as slam-eval --per-frame writes them.
void write_injected_csv(const std::string& path, const InjectedFailure& spec);

} // namespace slamfuse::test
