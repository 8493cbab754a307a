#include "stream/stage.hpp"

#include "stream/reader.hpp"

namespace slamfuse::stream {

void StageOutput::forward(const Record& record) {
    if (pending_ && record.type() != RecordType::StreamInfo && record.type() != RecordType::Provenance)
        writer();
    writer_.forward(record);
}

Writer& StageOutput::writer() {
    if (pending_) {
        pending_ = false;
        writer_.write(own_);
    }
    return writer_;
}

void StageOutput::finish() {
    writer().finish();
}

void forward_all(Reader& reader, StageOutput& output) {
    while (const Record* r = reader.next())
        output.forward(*r);
    output.finish();
}

} // namespace slamfuse::stream
