#pragma once
// How many frames a stream in a regular file holds, from its record headers alone: the total of a
// progress line (lib/cli/progress.hpp), known before the first record is read.
#include <cstdint>
#include <optional>

namespace slamfuse::stream {

/// Counts frames as FrameCounter does, over the stream that starts at `fd`'s current offset, reading
/// only its record headers with pread (no payload page is touched, the offset is not moved). Empty when
/// `fd` is not a regular file, or when the headers are not a complete, sound stream (the reader will
/// say why).
std::optional<std::uint64_t> count_frames(int fd);

/// Frames so far of a stream read in order: a data record whose frame id is above every one before
/// starts a frame (the records of one frame share its id, and frame ids grow along a stream).
class FrameCounter {
  public:
    /// Takes one record's type and frame id; returns true when it started a frame.
    bool add(std::uint32_t type, std::uint64_t frame_id);
    std::uint64_t frames() const { return frames_; }

  private:
    std::uint64_t frames_ = 0;
    std::uint64_t last_ = 0;
};

} // namespace slamfuse::stream
