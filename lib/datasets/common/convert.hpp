#pragma once
// The common shape of every dataset reader: options in, a stream out, and a report of what was found.
#include "stream/records.hpp"
#include "stream/writer.hpp"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// What a reader tells its user besides the stream: frames written and things worth a warning
/// (missing ground truth, nominal timestamps, dropped samples).
struct ConvertReport {
    std::uint64_t frames = 0;
    std::vector<std::string> warnings;
};

/// Every reader writes the stream head (info, then `provenance`), sensors, then frames; it never
/// writes the end record (the caller finishes the writer on success). Bad input throws DatasetError
/// naming the file; records written before the fault stay in the writer.
struct ConvertContext {
    stream::Writer& writer;
    stream::Provenance provenance;
    /// Told after each frame: frames written so far, and how many the reader will write (0: not known).
    /// A tool's progress line (lib/cli/progress.hpp) listens here; a reader prints nothing itself.
    std::function<void(std::uint64_t written, std::uint64_t total)> on_frame = {};
    /// Image files that are PNG or JPEG go into the stream as they are (encoded image records, decoded by
    /// stream/pixels.hpp when a stage needs pixels); false: every image is decoded into raw pixels.
    bool keep_encoded = false;
};

/// A reader's frame is written: counts it in `report` and tells `out.on_frame`.
inline void frame_written(ConvertContext& out, ConvertReport& report, std::uint64_t total) {
    ++report.frames;
    if (out.on_frame) out.on_frame(report.frames, total);
}

} // namespace slamfuse::datasets
