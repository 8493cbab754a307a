#pragma once
// Feed bytes to a Reader through each of its two paths: a memory-mapped regular file, and a pipe.
#include "stream/reader.hpp"
#include "support.hpp"

#include <csignal>
#include <cstring>
#include <doctest/doctest.h>
#include <fcntl.h>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

namespace slamfuse::test {

enum class ReadPath { Mapped, Pipe };
inline std::string name(ReadPath p) {
    return p == ReadPath::Mapped ? "mmap" : "pipe";
}
inline constexpr ReadPath kReadPaths[] = {ReadPath::Mapped, ReadPath::Pipe};

/// Calls f(reader) with a Reader over `bytes` read through `path`.
template <class F>
void with_reader(const std::vector<std::byte>& bytes, ReadPath path, F&& f,
                 stream::ReaderOptions options = {}) {
    std::signal(SIGPIPE, SIG_IGN);
    if (path == ReadPath::Mapped) {
        static const std::string file = temp_dir() + "/stream.slf"; // rewritten for every call
        write_file(file, bytes);
        const int fd = ::open(file.c_str(), O_RDONLY);
        REQUIRE(fd >= 0);
        {
            stream::Reader reader(fd, options);
            if (!bytes.empty()) CHECK(reader.mapped());
            f(reader);
        }
        ::close(fd);
        return;
    }
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    std::thread feeder([&] {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(fds[1], bytes.data() + done, bytes.size() - done);
            if (n <= 0) break; // the reader stopped early (EPIPE)
            done += static_cast<std::size_t>(n);
        }
        ::close(fds[1]);
    });
    {
        stream::Reader reader(fds[0], options);
        CHECK(!reader.mapped());
        f(reader);
    }
    ::close(fds[0]);
    feeder.join();
}

/// Byte offsets of every record header, found by walking the headers as docs/stream-format.md
/// describes (64-byte file header; each record: 64-byte header, payload_size at byte 8, padding to 64).
inline std::vector<std::uint64_t> record_offsets(const std::vector<std::byte>& bytes) {
    std::vector<std::uint64_t> offsets;
    std::uint64_t at = 64;
    while (at + 64 <= bytes.size()) {
        offsets.push_back(at);
        std::uint64_t size;
        std::memcpy(&size, bytes.data() + at + 8, 8);
        at += 64 + (size + 63) / 64 * 64;
    }
    return offsets;
}

} // namespace slamfuse::test
