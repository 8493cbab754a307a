#include "stream/source.hpp"

#include "stream/format.hpp"
#include "stream/reader.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/mman.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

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

class BlockSource final : public Source {
  public:
    BlockSource(int fd, std::size_t block_size)
        : fd_(fd), capacity_(padded(std::max<std::size_t>(block_size, kAlignment))),
          buffer_(allocate(capacity_)) {
        raise_pipe_size(fd);
    }
    std::size_t ensure(std::size_t n) override {
        while (end_ - begin_ < n && !eof_) {
            if (end_ == capacity_) make_room(n);
            const ssize_t got = ::read(fd_, buffer_.get() + end_, capacity_ - end_);
            if (got > 0) {
                end_ += static_cast<std::size_t>(got);
            } else if (got == 0) {
                eof_ = true;
            } else if (errno != EINTR) {
                throw std::system_error(errno, std::generic_category(), "read");
            }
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

    int fd_;
    std::size_t capacity_;
    Buffer buffer_;
    std::size_t begin_ = 0, end_ = 0;
    bool eof_ = false;
};

} // namespace

void Source::copy(void* out, std::size_t n) const {
    std::memcpy(out, data(), n);
}

std::unique_ptr<Source> open_source(int fd, bool allow_mmap, std::size_t block_size) {
    struct stat st {};
    if (allow_mmap && ::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
        const off_t start = ::lseek(fd, 0, SEEK_CUR);
        if (start >= 0 && start % static_cast<off_t>(kAlignment) == 0 && start <= st.st_size)
            return std::make_unique<MappedSource>(fd, static_cast<std::uint64_t>(start),
                                                  static_cast<std::uint64_t>(st.st_size));
    }
    return std::make_unique<BlockSource>(fd, block_size);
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
