#pragma once
#include "stream/format.hpp"
#include "stream/records.hpp"

#include <cstddef>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

namespace slamfuse::stream {

/// One record as read. `payload` points into the memory mapping (valid for the reader's lifetime)
/// or into the pipe reader's buffer (valid until the next call to Reader::next).
struct Record {
    RecordHeader header{};
    std::span<const std::byte> payload;
    std::uint64_t offset = 0; // byte offset of the header from the start of the stream
    /// When the stream is a mapped regular file: that file and the payload's offset in it, so that a
    /// forwarded payload can go from the page cache to the output in the kernel (sendfile). Else -1.
    int file_fd = -1;
    std::uint64_t file_offset = 0;
    RecordType type() const { return static_cast<RecordType>(header.type); }
    RecordMeta meta() const { return {header.sensor_id, header.frame_id, header.stamp_ns}; }
};

struct ReaderOptions {
    std::uint64_t max_payload = kDefaultMaxPayload; // larger claims are corruption; never allocated
    bool verify_payload_crc = false;                // headers are always checked
    bool allow_mmap = true;                         // false: always the pipe path (for tests, benchmarks)
    std::size_t block_size = 4u << 20;              // first buffer of the pipe path; it grows as records need
};

class Source; // reader.cpp

/// Reads a stream from a file descriptor: memory-mapped when it is a regular file (starting at its
/// current offset, the size at open taken as final), else in large blocks. Checks the magic and
/// version, every header CRC, sequence numbers, that stream info comes first, that data names a
/// declared sensor, and the end record's count. A fault throws StreamError after every good record
/// before it was returned.
class Reader {
  public:
    explicit Reader(int fd, ReaderOptions options = {});
    ~Reader();
    Reader(const Reader&) = delete;
    Reader& operator=(const Reader&) = delete;

    /// The next record, or nullptr after the end record of a complete stream.
    /// Unknown ancillary records are returned as they are; unknown critical ones throw.
    const Record* next();

    bool mapped() const;
    bool complete() const { return complete_; }
    std::uint16_t version_minor() const { return minor_; }
    /// Byte offset just after the last good record (the stream's length once complete).
    std::uint64_t good_bytes() const { return good_bytes_; }
    std::uint64_t records_read() const { return records_; }

    /// Sensor descriptions seen so far, by id.
    const std::map<std::uint16_t, SensorInfo>& sensors() const { return sensors_; }
    const SensorInfo& sensor(std::uint16_t id) const;
    /// The stream info record (after the first call to next()).
    const StreamInfo& info() const { return info_; }

  private:
    void read_file_header();
    void check_record(const Record& r);

    std::unique_ptr<Source> source_;
    ReaderOptions options_;
    Record current_;
    std::uint16_t minor_ = 0;
    std::uint64_t good_bytes_ = 0;
    std::uint64_t records_ = 0;
    bool complete_ = false;
    std::map<std::uint16_t, SensorInfo> sensors_;
    StreamInfo info_;
};

/// Touch every page of a (mapped) span so that later reads do not fault: call before starting a clock.
void prefault(std::span<const std::byte> bytes);

/// Raise a pipe's capacity to `bytes` (F_SETPIPE_SZ); a no-op on anything but a pipe.
void raise_pipe_size(int fd, int bytes = 1 << 20);

} // namespace slamfuse::stream
