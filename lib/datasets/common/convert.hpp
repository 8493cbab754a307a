#pragma once
// The common shape of every dataset reader: options in, a stream out, and a report of what was found.
#include "stream/records.hpp"
#include "stream/writer.hpp"

#include <cstdint>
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
};

} // namespace slamfuse::datasets
