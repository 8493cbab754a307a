#pragma once
// The output side of a pipeline stage: forward what it does not consume, append its own records.
#include "stream/records.hpp"
#include "stream/writer.hpp"

namespace slamfuse::stream {

class Reader;
struct Record;

/// Wraps a Writer for a stage. The stage's provenance record goes out after the stream info and the
/// provenance of earlier stages, before anything else, so that provenance reads in pipeline order.
class StageOutput {
  public:
    StageOutput(Writer& writer, Provenance own) : writer_(writer), own_(std::move(own)) {}

    void forward(const Record& record);
    /// The writer, for the stage's own records (provenance is written first if still pending).
    Writer& writer();
    void finish();

  private:
    Writer& writer_;
    Provenance own_;
    bool pending_ = true;
};

/// Forwards every remaining record of `reader` and finishes the output. A fault in the input
/// propagates after every good record before it went out; the output then has no end record.
void forward_all(Reader& reader, StageOutput& output);

} // namespace slamfuse::stream
