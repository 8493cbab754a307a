#pragma once
// Where a Reader's bytes come from: a memory mapping of a regular file, blocks read from a pipe, or blocks
// decompressed from a compressed file or pipe (compression.hpp).
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

namespace slamfuse::stream {

class Source {
  public:
    virtual ~Source() = default;
    /// Make `n` bytes from the current position available; returns how many are (fewer only at EOF).
    virtual std::size_t ensure(std::size_t n) = 0;
    /// The current position's bytes; valid until the next ensure().
    virtual const std::byte* data() const = 0;
    virtual void consume(std::size_t n) = 0;
    /// Copy `n` bytes at the current position (after ensure(n)). A mapped source reads them with pread,
    /// so that scanning record headers never faults in the mapping's pages.
    virtual void copy(void* out, std::size_t n) const;
    virtual bool mapped() const = 0;
    /// A mapped source's file descriptor and the file offset of the current position; -1 otherwise.
    virtual int file_fd() const { return -1; }
    virtual std::uint64_t file_offset() const { return 0; }
    /// Why the bytes ended early, for a truncation message ("" when the input just ended).
    virtual std::string truncation_note() const { return {}; }
    /// After the stream's end record: a compressed source reads its compressed data to their end and
    /// throws StreamError when they were cut or are corrupt (the bytes it decompresses there are dropped).
    virtual void finish() {}
    /// Bytes consumed since the stream's start.
    std::uint64_t position() const { return position_; }

  protected:
    std::uint64_t position_ = 0;
};

/// A decompressing block reader when the first bytes are those of gzip, xz or zstd; else a mapping when
/// `fd` is a regular file positioned at a 64-byte boundary (and `allow_mmap`), else a block reader whose
/// buffer grows only as bytes arrive.
std::unique_ptr<Source> open_source(int fd, bool allow_mmap, std::size_t block_size);

} // namespace slamfuse::stream
