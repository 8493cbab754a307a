#pragma once
#include "stream/compression.hpp"
#include "stream/format.hpp"
#include "stream/records.hpp"

#include <cstddef>
#include <initializer_list>
#include <memory>
#include <span>
#include <vector>

namespace slamfuse::stream {

struct Record;

struct WriterOptions {
    bool payload_crc = true;            // CRC-32C of every payload this writer encodes
    std::size_t buffer_size = 1u << 20; // small records are gathered; large payloads go out directly
    // The system calls on a thread of the writer's own, so that a stage computes while its output drains
    // into a slow next stage: gathered records and sendfile ranges are queued in order (the caller's
    // memory is never referenced after a call returns; a large payload from it is written at once, after
    // the queue). A write error surfaces at a later call, finish() or flush(). The files of forwarded
    // records must stay open until then (or until the writer is destroyed, which writes the queue first).
    bool background = false;
    // Compressed output (compression.hpp): every byte goes through the compressor (no sendfile), whose
    // trailer goes out at finish() or, after a failure, when the writer is destroyed, so that the records
    // written before the failure still decompress (and read as a truncated stream).
    Compression compression = Compression::None;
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
    /// Everything written so far is out (in the background mode too, once it returns); with compression:
    /// handed to the compressor, which writes it as its blocks fill and at finish().
    void flush();
    std::uint64_t records() const { return sequence_; }
    std::uint64_t bytes() const { return bytes_; }

  private:
    struct Background;
    void emit(RecordHeader header, std::span<const std::byte> head, std::span<const std::byte> body);
    void append(std::span<const std::byte> bytes);
    void hand_over();                     // the gathered bytes to the output (queued in the background mode)
    std::vector<std::byte> take_buffer(); // the gathered bytes, leaving an empty buffer in their place
    void drain();                         // waits until the queue is out; rethrows its write error

    int fd_;
    WriterOptions options_;
    std::unique_ptr<Encoder> encoder_;
    std::unique_ptr<Background> background_;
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
