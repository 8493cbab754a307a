// libFuzzer target: the adapter protocol's handshake decoding (lib/run/protocol.hpp). The input is the
// payload of a stream info record (its JSON), decoded as the stream reader's caller does, then as
// slam-run's request (the adapter's side) and as an adapter's hello (slam-run's side). Any payload ends
// in a request and a hello, a StreamError (a bad payload) or the protocol's std::runtime_error.
#include "run/protocol.hpp"
#include "stream/error.hpp"
#include "stream/reader.hpp"

#include <span>

using namespace slamfuse;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    stream::Record record;
    record.header.type = static_cast<std::uint32_t>(stream::RecordType::StreamInfo);
    record.header.payload_size = size;
    record.payload = std::span(reinterpret_cast<const std::byte*>(data), size);
    stream::StreamInfo info;
    try {
        info = stream::decode<stream::StreamInfo>(record);
    } catch (const stream::StreamError&) {
        return 0;
    }
    try {
        (void)run::decode_request(info);
    } catch (const std::runtime_error&) {
    }
    try {
        (void)run::decode_hello(info);
    } catch (const std::runtime_error&) {
    }
    return 0;
}
