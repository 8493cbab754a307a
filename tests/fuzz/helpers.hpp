#pragma once
// Test helpers: run the fuzzer over streams in memory, read records back, load real data slices.
#include "fuzz/config.hpp"
#include "fuzz/fuzzer.hpp"
#include "stream/reader.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace slamfuse::test {

struct OwnedRecord {
    stream::RecordHeader header;
    std::vector<std::byte> payload;
    stream::Record view() const {
        stream::Record r;
        r.header = header;
        r.payload = payload;
        return r;
    }
};

/// A file descriptor over bytes (a temporary file, so readers map it).
int bytes_fd(const std::vector<std::byte>& bytes);
std::vector<OwnedRecord> read_records(const std::vector<std::byte>& bytes);
/// Runs the fuzz stage as slam-fuzz does (index from a first pass) and returns the output stream.
std::vector<std::byte> fuzz_bytes(const std::string& config_json, const std::vector<std::byte>& input);
/// The data records of one sensor.
std::vector<OwnedRecord> of_sensor(const std::vector<OwnedRecord>& records, std::uint16_t sensor,
                                   std::uint32_t type);

} // namespace slamfuse::test
