#include "stream/source.hpp"

#include "stream/compression.hpp"
#include "stream/error.hpp"
#include "stream/format.hpp"
#include "stream/reader.hpp"

#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/mman.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace slamfuse::stream {
namespace {

class MappedSource final : public Source {
  public:
    MappedSource(int fd, std::uint64_t start, std::uint64_t size) : fd_(fd), start_(start), size_(size) {
        if (size_ > start_) {
            void* base = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
            if (base == MAP_FAILED) throw std::system_error(errno, std::generic_category(), "mmap");
            base_ = static_cast<const std::byte*>(base);
        }
    }
    ~MappedSource() override {
        if (base_) ::munmap(const_cast<std::byte*>(base_), size_);
        // Leave the descriptor just past what was read, as a reading tool would.
        ::lseek(fd_, static_cast<off_t>(start_ + position_), SEEK_SET);
    }
    std::size_t ensure(std::size_t n) override {
        const std::uint64_t left = size_ - start_ - position_;
        return static_cast<std::size_t>(std::min<std::uint64_t>(n, left));
    }
    const std::byte* data() const override { return base_ + start_ + position_; }
    void consume(std::size_t n) override { position_ += n; }
    bool mapped() const override { return true; }
    void copy(void* out, std::size_t n) const override {
        if (::pread(fd_, out, n, static_cast<off_t>(start_ + position_)) == static_cast<ssize_t>(n)) return;
        Source::copy(out, n);
    }
    int file_fd() const override { return fd_; }
    std::uint64_t file_offset() const override { return start_ + position_; }

  private:
    int fd_;
    std::uint64_t start_, size_;
    const std::byte* base_ = nullptr;
};

struct FreeDeleter {
    void operator()(std::byte* p) const { std::free(p); }
};
using Buffer = std::unique_ptr<std::byte[], FreeDeleter>;

Buffer allocate(std::size_t bytes) {
    auto* p = static_cast<std::byte*>(std::aligned_alloc(kAlignment, padded(bytes)));
    if (!p) throw std::bad_alloc();
    return Buffer(p);
}

// Blocks in one 64-byte-aligned buffer that grows only as bytes arrive; read_some() says where from.
class BlockSource : public Source {
  public:
    explicit BlockSource(std::size_t block_size)
        : capacity_(padded(std::max<std::size_t>(block_size, kAlignment))), buffer_(allocate(capacity_)) {}
    std::size_t ensure(std::size_t n) override {
        while (end_ - begin_ < n && !eof_) {
            if (end_ == capacity_) make_room(n);
            const std::size_t got = read_some(buffer_.get() + end_, capacity_ - end_);
            if (got > 0)
                end_ += got;
            else
                eof_ = true;
        }
        return std::min(n, end_ - begin_);
    }
    const std::byte* data() const override { return buffer_.get() + begin_; }
    void consume(std::size_t n) override {
        begin_ += n;
        position_ += n;
        if (begin_ == end_) begin_ = end_ = 0;
    }
    bool mapped() const override { return false; }
    /// The bytes read and not consumed, leaving none.
    std::vector<std::byte> take_unread() {
        std::vector<std::byte> out(buffer_.get() + begin_, buffer_.get() + end_);
        begin_ = end_ = 0;
        return out;
    }

  protected:
    /// Up to `n` bytes into `out`; 0 at the end of the input.
    virtual std::size_t read_some(std::byte* out, std::size_t n) = 0;

  private:
    // Called when the buffer is full: move the unread tail to the front (records start at 64-byte
    // offsets, so alignment is kept), or, when it is all unread, double the buffer (never beyond `n`).
    // Growth thus follows the bytes that actually arrive, whatever size a header claims.
    void make_room(std::size_t n) {
        const std::size_t held = end_ - begin_;
        if (begin_ > 0) {
            std::memmove(buffer_.get(), buffer_.get() + begin_, held);
            begin_ = 0;
            end_ = held;
            return;
        }
        const std::size_t wanted = std::min<std::size_t>(padded(n), capacity_ * 2);
        Buffer bigger = allocate(wanted);
        std::memcpy(bigger.get(), buffer_.get(), held);
        buffer_ = std::move(bigger);
        capacity_ = wanted;
    }

    std::size_t capacity_;
    Buffer buffer_;
    std::size_t begin_ = 0, end_ = 0;
    bool eof_ = false;
};

/// A pipe, a socket, or a file that is not mapped.
class PipeSource final : public BlockSource {
  public:
    PipeSource(int fd, std::size_t block_size) : BlockSource(block_size), fd_(fd) { raise_pipe_size(fd); }

  private:
    std::size_t read_some(std::byte* out, std::size_t n) override {
        for (;;) {
            const ssize_t got = ::read(fd_, out, n);
            if (got >= 0) return static_cast<std::size_t>(got);
            if (errno != EINTR) throw std::system_error(errno, std::generic_category(), "read");
        }
    }

    int fd_;
};

/// A compressed input, decompressed block by block. Truncated data end the bytes early (the reader then
/// reports a truncated stream, with truncation_note()); corrupt data are a StreamError at the offset of
/// the first byte that could not be decompressed.
class DecodingSource final : public BlockSource {
  public:
    DecodingSource(Compression compression, std::unique_ptr<Decoder> decoder, std::size_t block_size)
        : BlockSource(block_size), compression_(compression), decoder_(std::move(decoder)) {}

    std::string truncation_note() const override {
        return decoder_->status() == Decoder::Status::Truncated
                   ? " (the " + std::string(compression_name(compression_)) +
                         " data end early: the file was cut)"
                   : std::string();
    }
    void finish() override {
        std::vector<std::byte> rest(64 * 1024);
        while (read_some(rest.data(), rest.size()) > 0) {
        }
        if (decoder_->status() == Decoder::Status::Truncated)
            throw StreamError("truncated " + std::string(compression_name(compression_)) +
                                  " data after the end record: the file was cut",
                              decoded_);
    }

  private:
    std::size_t read_some(std::byte* out, std::size_t n) override {
        const std::size_t got = decoder_->read(out, n);
        decoded_ += got;
        if (got == 0 && decoder_->status() == Decoder::Status::Corrupt)
            throw StreamError("corrupt " + std::string(compression_name(compression_)) +
                                  " data: " + decoder_->message(),
                              decoded_);
        return got;
    }

    Compression compression_;
    std::unique_ptr<Decoder> decoder_;
    std::uint64_t decoded_ = 0; // decompressed bytes so far
};

} // namespace

void Source::copy(void* out, std::size_t n) const {
    std::memcpy(out, data(), n);
}

std::unique_ptr<Source> open_source(int fd, bool allow_mmap, std::size_t block_size) {
    struct stat st {};
    if (allow_mmap && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        const off_t start = ::lseek(fd, 0, SEEK_CUR);
        if (start >= 0 && start % static_cast<off_t>(kAlignment) == 0 && start <= st.st_size) {
            // The first bytes by pread: the offset stays, and a plain stream's mapping is untouched.
            std::array<std::byte, kCompressionMagicSize> first{};
            const ssize_t got = ::pread(fd, first.data(), first.size(), start);
            const Compression c =
                compression_of_magic({first.data(), got > 0 ? static_cast<std::size_t>(got) : 0});
            if (c != Compression::None)
                return std::make_unique<DecodingSource>(c, open_decoder(c, fd, {}), block_size);
            return std::make_unique<MappedSource>(fd, static_cast<std::uint64_t>(start),
                                                  static_cast<std::uint64_t>(st.st_size));
        }
    }
    auto pipe = std::make_unique<PipeSource>(fd, block_size);
    const std::size_t got = pipe->ensure(kCompressionMagicSize);
    const Compression c = compression_of_magic({pipe->data(), got});
    if (c == Compression::None) return pipe;
    return std::make_unique<DecodingSource>(c, open_decoder(c, fd, pipe->take_unread()), block_size);
}

void raise_pipe_size(int fd, int bytes) {
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISFIFO(st.st_mode)) ::fcntl(fd, F_SETPIPE_SZ, bytes);
}

void prefault(std::span<const std::byte> bytes) {
    constexpr std::size_t kPage = 4096;
    volatile std::byte sink{};
    for (std::size_t i = 0; i < bytes.size(); i += kPage)
        sink = bytes[i];
    if (!bytes.empty()) sink = bytes.back();
    (void)sink;
}

} // namespace slamfuse::stream
