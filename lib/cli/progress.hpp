#pragma once
// The progress line of a long job (docs/cli.md, "Progress"): how much is done of how much (when known), the
// rate and the time left, on stderr, redrawn in place at most 10 times a second; only when stderr is a
// terminal and not --quiet. A warning or note (cli::warn, cli::note) clears the line before it is printed,
// and so does an error (the line's owner is destroyed before the error is reported).
#include "stream/frame_count.hpp"

#include <cstdint>
#include <string>

namespace slamfuse::stream {
struct Record;
}

namespace slamfuse::cli {

/// Whether this stage shows a progress line: not `quiet`, stderr a terminal, and the stage does not hand its
/// stream on through stdout to a later stage (`stream_on_stdout` and stdout a pipe or socket): in a
/// pipeline sharing one terminal only the last stage draws, and its count is the pipeline's.
bool progress_wanted(bool quiet, bool stream_on_stdout);

/// One line "<tool>: 120/200 frames (60%), 35.1 frames/s, 2 s left", or "<tool>: 120 frames, 35.1 frames/s"
/// with no total. The first update draws at once, later ones when 0.1 s have passed; finish() draws the
/// final count ("200/200 frames in 5.7 s, 35.1 frames/s") and ends the line. Disabled, it draws nothing.
class Progress {
  public:
    explicit Progress(bool enabled, std::uint64_t total = 0, std::string unit = "frames");
    ~Progress(); // without finish(): clears the line (an error is about to be printed)
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void set_total(std::uint64_t total) { total_ = total; }
    /// `done` units so far.
    void update(std::uint64_t done);
    /// A stream's record: counts its frames (stream::FrameCounter) and updates.
    void record(const stream::Record& record);
    /// Draws the final count and ends the line (when anything was drawn); nothing is drawn after.
    void finish();
    /// Clears a drawn line, so that a message starts at column 0; the next update draws again.
    void clear();

  private:
    static constexpr double kNever = 1e9;
    void draw(double now, bool final);

    bool enabled_;
    std::uint64_t total_, done_ = 0;
    std::string unit_;
    double started_, drawn_at_ = -kNever;
    bool drawn_ = false, on_screen_ = false; // drawn at least once; a line is open now
    stream::FrameCounter frames_;
};

/// The line of a stage that reads a stream from `input_fd` (call before its stream::Reader is made): its
/// total is stream::count_frames of the input when that is a regular file, else unknown.
Progress stream_progress(int input_fd, bool quiet, bool stream_on_stdout);

/// Clears the line of the Progress now on screen, if any (cli::warn and cli::note call it).
void clear_progress_line();

} // namespace slamfuse::cli
