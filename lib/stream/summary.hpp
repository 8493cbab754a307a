#pragma once
// What `slam-convert info` reports: a scan of a whole stream.
#include "stream/records.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace slamfuse::stream {

class Reader;

struct StreamSummary {
    struct Count {
        std::uint64_t records = 0;
        std::uint64_t payload_bytes = 0;
    };
    StreamInfo info;
    std::vector<Provenance> provenance;
    std::map<std::uint16_t, SensorInfo> sensors;
    std::map<std::pair<std::uint32_t, std::uint16_t>, Count> counts; // by (type, sensor)
    std::uint64_t records = 0;                                       // without the end record
    std::uint64_t frames = 0;                                        // distinct frame ids
    std::int64_t first_stamp_ns = 0, last_stamp_ns = 0;              // over sensor data
    bool has_stamps = false;
    bool mapped = false;
    std::uint16_t version_minor = 0;
    bool complete = false;
    std::uint64_t good_bytes = 0; // offset just past the last good record
    std::string error;            // why the scan stopped early, if it did
};

/// Scans the rest of the stream. A stream fault does not throw: it ends the scan and is recorded.
StreamSummary summarize(Reader& reader);

std::string to_text(const StreamSummary& summary);
std::string to_json(const StreamSummary& summary);

} // namespace slamfuse::stream
