#pragma once
#include "stream/format.hpp"
#include "stream/records.hpp"

#include <cstddef>
#include <initializer_list>
#include <span>
#include <vector>

namespace slamfuse::stream {

struct Record;

struct WriterOptions {
    bool payload_crc = true;            // CRC-32C of every payload this writer encodes
    std::size_t buffer_size = 1u << 20; // small records are gathered; large payloads go out directly
};

/// Writes a stream to a file descriptor. The file header goes out at construction; finish() writes
/// the end record. A writer destroyed without finish() leaves a stream that readers see as truncated,
/// which is how a failing stage marks its output incomplete. Write errors throw std::system_error,
/// EPIPE throws BrokenPipe.
class Writer {
  public:
    explicit Writer(int fd, WriterOptions options = {});
    ~Writer();
    Writer(const Writer&) = delete;
    Writer& operator=(const Writer&) = delete;

    void write(RecordType type, const RecordMeta& meta, const Payload& payload);
    template <class T> void write(const RecordMeta& meta, const T& value) {
        write(RecordTypeOf<T>::value, meta, encode(value));
    }
    /// Metadata records (stream info, provenance) belong to no frame.
    template <class T> void write(const T& value) { write(RecordMeta{}, value); }
    /// A sensor description is written under its own id.
    void write(const SensorInfo& sensor);

    /// Pass a record on unchanged (type, meta, payload and its CRC); only the sequence is renumbered.
    /// A large payload of a mapped file goes from the page cache to the output in the kernel
    /// (sendfile); others are written straight from where they are, with no intermediate copy.
    void forward(const Record& record);

    void finish();
    void flush();
    std::uint64_t records() const { return sequence_; }
    std::uint64_t bytes() const { return bytes_; }

  private:
    void emit(RecordHeader header, std::span<const std::byte> head, std::span<const std::byte> body);
    void append(std::span<const std::byte> bytes);
    void write_all(std::initializer_list<std::span<const std::byte>> parts);
    void send_file(int in_fd, std::uint64_t offset, std::uint64_t size);

    int fd_;
    WriterOptions options_;
    std::vector<std::byte> buffer_;
    std::uint64_t sequence_ = 0;
    std::uint64_t bytes_ = 0;
    bool finished_ = false;
};

/// Build a record header with its CRCs (payload CRC only when `payload_crc`).
RecordHeader make_header(RecordType type, const RecordMeta& meta, std::uint64_t sequence,
                         std::span<const std::byte> head, std::span<const std::byte> body, bool payload_crc);
FileHeader make_file_header();
std::uint32_t header_crc(const RecordHeader& header);
std::uint32_t header_crc(const FileHeader& header);

} // namespace slamfuse::stream
