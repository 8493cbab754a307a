#include "stream/writer.hpp"

#include "stream/crc32c.hpp"
#include "stream/error.hpp"
#include "stream/reader.hpp"

#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <stdexcept>
#include <sys/sendfile.h>
#include <sys/uio.h>
#include <system_error>
#include <thread>
#include <unistd.h>

namespace slamfuse::stream {
namespace {

constexpr std::byte kZeros[kAlignment]{};
// A mapped payload at least this large is forwarded by sendfile: below it, copying into the buffer
// costs less than the extra system calls.
constexpr std::size_t kSendfileMin = 64 * 1024;

std::span<const std::byte> padding_for(std::uint64_t payload) {
    return {kZeros, static_cast<std::size_t>(padded(payload) - payload)};
}

template <class T> std::span<const std::byte> bytes_of(const T& value) {
    return {reinterpret_cast<const std::byte*>(&value), sizeof(T)};
}

// writev straight from the caller's memory (a mapping, pixels, points), resuming after partial writes.
void write_all(int fd, std::initializer_list<std::span<const std::byte>> parts) {
    iovec iov[8];
    int count = 0;
    for (auto p : parts)
        if (!p.empty()) iov[count++] = {const_cast<std::byte*>(p.data()), p.size()};
    iovec* first = iov;
    while (count > 0) {
        const ssize_t n = ::writev(fd, first, count);
        if (n < 0) {
            if (errno == EINTR) continue;
            if (errno == EPIPE) throw BrokenPipe();
            throw std::system_error(errno, std::generic_category(), "write");
        }
        auto left = static_cast<std::size_t>(n);
        while (count > 0 && left >= first->iov_len) {
            left -= first->iov_len;
            ++first;
            --count;
        }
        if (count > 0) {
            first->iov_base = static_cast<char*>(first->iov_base) + left;
            first->iov_len -= left;
        }
    }
}

/// Where the bytes go: the descriptor, or the compressor in front of it.
struct Sink {
    int fd;
    Encoder* encoder = nullptr;
};

/// Runs a compressor call; the reader of our output going away is a BrokenPipe, as for plain output.
template <class F> void compressing(F&& call) {
    try {
        call();
    } catch (const std::system_error& e) {
        if (e.code().value() == EPIPE) throw BrokenPipe();
        throw;
    }
}

void write_all(const Sink& sink, std::initializer_list<std::span<const std::byte>> parts) {
    if (!sink.encoder) return write_all(sink.fd, parts);
    compressing([&] {
        for (auto p : parts)
            if (!p.empty()) sink.encoder->write(p);
    });
}

void send_file(int fd, int in_fd, std::uint64_t offset, std::uint64_t size) {
    auto off = static_cast<off_t>(offset);
    while (size > 0) {
        const ssize_t n = ::sendfile(fd, in_fd, &off, size);
        if (n < 0) {
            if (errno == EINTR || errno == EAGAIN) continue;
            if (errno == EPIPE) throw BrokenPipe();
            throw std::system_error(errno, std::generic_category(), "sendfile");
        }
        if (n == 0) throw std::runtime_error("sendfile: the input file shrank while being read");
        size -= static_cast<std::uint64_t>(n);
    }
}

/// One piece of output in order: bytes, then optionally a range of a file (sendfile) and its padding.
struct Chunk {
    std::vector<std::byte> bytes;
    int file_fd = -1;
    std::uint64_t offset = 0, size = 0, padding = 0;
};

void put(const Sink& sink, const Chunk& c) {
    write_all(sink, {std::span<const std::byte>(c.bytes)});
    if (c.file_fd < 0) return;
    send_file(sink.fd, c.file_fd, c.offset, c.size); // never with a compressor (Writer::forward)
    write_all(sink, {std::span<const std::byte>(kZeros, c.padding)});
}

} // namespace

/// The writer's own thread and its queue of chunks (at most kDepth waiting: a bound on memory and on how
/// far the stage runs ahead of its output).
struct Writer::Background {
    static constexpr std::size_t kDepth = 8;
    Sink sink;
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Chunk> queue;
    std::vector<std::vector<std::byte>> spares; // written chunks' buffers, for reuse
    bool busy = false, stop = false;
    std::exception_ptr error;
    std::thread thread;

    explicit Background(Sink out) : sink(out), thread([this] { run(); }) {}
    ~Background() {
        {
            std::lock_guard lock(mutex);
            stop = true;
        }
        changed.notify_all();
        thread.join(); // the queue goes out first: every good record reaches the next stage
    }
    void run() {
        std::unique_lock lock(mutex);
        for (;;) {
            changed.wait(lock, [&] { return stop || !queue.empty(); });
            if (queue.empty()) return;
            Chunk c = std::move(queue.front());
            queue.pop_front();
            busy = true;
            lock.unlock();
            std::exception_ptr failed;
            try {
                if (!error) put(sink, c);
            } catch (...) {
                failed = std::current_exception();
            }
            lock.lock();
            c.bytes.clear();
            if (spares.size() < kDepth) spares.push_back(std::move(c.bytes));
            busy = false;
            if (failed && !error) error = failed;
            changed.notify_all();
        }
    }
    void push(Chunk c) {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return queue.size() < kDepth || error; });
        if (error) std::rethrow_exception(error);
        queue.push_back(std::move(c));
        changed.notify_all();
    }
    void wait_idle() {
        std::unique_lock lock(mutex);
        changed.wait(lock, [&] { return (queue.empty() && !busy) || error; });
        if (error) std::rethrow_exception(error);
    }
    std::vector<std::byte> spare() {
        std::lock_guard lock(mutex);
        if (spares.empty()) return {};
        std::vector<std::byte> out = std::move(spares.back());
        spares.pop_back();
        return out;
    }
};

std::uint32_t header_crc(const RecordHeader& h) {
    return crc32c(&h, offsetof(RecordHeader, header_crc));
}
std::uint32_t header_crc(const FileHeader& h) {
    return crc32c(&h, offsetof(FileHeader, crc));
}

FileHeader make_file_header() {
    FileHeader h{};
    std::memcpy(h.magic.data(), kMagic.data(), kMagic.size());
    h.major = kVersionMajor;
    h.minor = kVersionMinor;
    h.header_size = sizeof(FileHeader);
    h.crc = header_crc(h);
    return h;
}

RecordHeader make_header(RecordType type, const RecordMeta& meta, std::uint64_t sequence,
                         std::span<const std::byte> head, std::span<const std::byte> body, bool payload_crc) {
    RecordHeader h{};
    h.type = static_cast<std::uint32_t>(type);
    h.payload_size = head.size() + body.size();
    h.sequence = sequence;
    h.frame_id = meta.frame_id;
    h.stamp_ns = meta.stamp_ns;
    h.sensor_id = meta.sensor_id;
    if (payload_crc) {
        h.flags |= kFlagPayloadCrc;
        h.payload_crc = crc32c(body.data(), body.size(), crc32c(head.data(), head.size()));
    }
    h.header_crc = header_crc(h);
    return h;
}

Writer::Writer(int fd, WriterOptions options) : fd_(fd), options_(options) {
    raise_pipe_size(fd);
    if (options_.compression != Compression::None) encoder_ = open_encoder(options_.compression, fd);
    if (options_.background) background_ = std::make_unique<Background>(Sink{fd, encoder_.get()});
    buffer_.reserve(options_.buffer_size);
    const FileHeader h = make_file_header();
    append(bytes_of(h));
}

Writer::~Writer() {
    try {
        hand_over(); // every good record reaches the next stage, even when this stage fails
    } catch (...) {
    }
    background_.reset(); // writes what is queued, then ends its thread
    try {
        if (encoder_ && !finished_) encoder_->finish(); // what was written decompresses
    } catch (...) {
    }
}

void Writer::write(RecordType type, const RecordMeta& meta, const Payload& payload) {
    const std::span<const std::byte> head(payload.head);
    emit(make_header(type, meta, sequence_, head, payload.body, options_.payload_crc), head, payload.body);
}

void Writer::write(const SensorInfo& sensor) {
    write(RecordMeta{sensor.id, kNoFrame, 0}, sensor);
}

void Writer::forward(const Record& record) {
    RecordHeader h = record.header;
    h.sequence = sequence_;
    h.header_crc = header_crc(h);
    if (record.file_fd >= 0 && record.payload.size() >= kSendfileMin && !encoder_) {
        // A large payload of a mapped file goes from the page cache to the output inside the kernel:
        // no copy through user space, and no page faults on the mapping.
        ++sequence_;
        bytes_ += sizeof h + padded(h.payload_size);
        append(bytes_of(h));
        const std::size_t padding = padding_for(h.payload_size).size();
        if (background_)
            return background_->push(
                {take_buffer(), record.file_fd, record.file_offset, record.payload.size(), padding});
        write_all(fd_, {std::span<const std::byte>(buffer_)});
        buffer_.clear();
        send_file(fd_, record.file_fd, record.file_offset, record.payload.size());
        write_all(fd_, {padding_for(h.payload_size)});
        return;
    }
    emit(h, record.payload, {});
}

void Writer::finish() {
    if (finished_) return;
    write(RecordMeta{}, End{sequence_});
    flush();
    if (encoder_) compressing([&] { encoder_->finish(); });
    finished_ = true;
}

void Writer::emit(RecordHeader h, std::span<const std::byte> head, std::span<const std::byte> body) {
    const std::uint64_t payload = head.size() + body.size();
    const std::uint64_t total = sizeof h + padded(payload);
    ++sequence_;
    bytes_ += total;
    if (total <= options_.buffer_size / 4) {
        if (buffer_.size() + total > options_.buffer_size) hand_over();
        append(bytes_of(h));
        append(head);
        append(body);
        append(padding_for(payload));
        return;
    }
    flush(); // the caller's memory is written now, after everything before it
    write_all(Sink{fd_, encoder_.get()}, {bytes_of(h), head, body, padding_for(payload)});
}

void Writer::append(std::span<const std::byte> bytes) {
    buffer_.insert(buffer_.end(), bytes.begin(), bytes.end());
}

void Writer::hand_over() {
    if (buffer_.empty()) return;
    if (!background_) {
        write_all(Sink{fd_, encoder_.get()}, {std::span<const std::byte>(buffer_)});
        buffer_.clear();
        return;
    }
    background_->push(Chunk{take_buffer()});
}

std::vector<std::byte> Writer::take_buffer() {
    std::vector<std::byte> out = background_->spare();
    if (out.capacity() < options_.buffer_size) out.reserve(options_.buffer_size);
    out.swap(buffer_);
    return out;
}

void Writer::flush() {
    hand_over();
    drain();
}

void Writer::drain() {
    if (background_) background_->wait_idle();
}

} // namespace slamfuse::stream
