// Compressed streams (gzip, xz, zstd): detection by the first bytes, the system tools' view of what the
// writer wrote, every record read back on both paths, and cut or corrupt files: the whole records first,
// then a clear error. The expected records of a cut file come from tests/stream/reference_compressed.py.
#include "read_paths.hpp"
#include "sample_streams.hpp"
#include "stream/compression.hpp"
#include "stream/error.hpp"
#include "stream/writer.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <sstream>
#include <thread>
#include <unistd.h>

using namespace slamfuse;
using namespace slamfuse::stream;

namespace {

struct Format {
    Compression compression;
    const char* name; // also the system tool and the reference script's word
    const char* suffix;
};
constexpr Format kFormats[] = {
    {Compression::Gzip, "gzip", ".gz"}, {Compression::Xz, "xz", ".xz"}, {Compression::Zstd, "zstd", ".zst"}};

// Frames large enough for several compressed blocks of every format (zstd: 128 KiB blocks).
const test::SampleSpec kSpec{30, 160, 120, 400, 8, 100'000'000};

std::vector<std::byte> bytes_of(const std::string& s) {
    const auto* p = reinterpret_cast<const std::byte*>(s.data());
    return {p, p + s.size()};
}

/// The sample stream written compressed to a fresh file; returns its path. `finish` = false leaves out
/// the end record (a failed stage's output).
std::string write_compressed(const Format& f, bool finish = true) {
    const std::string path = test::temp_dir() + "/sample.slf" + f.suffix;
    const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    {
        Writer writer(fd, {.compression = f.compression});
        test::write_sample(writer, kSpec, finish);
    }
    ::close(fd);
    return path;
}

struct Outcome {
    std::vector<std::vector<std::byte>> records; // header (sequence renumbered as read) + payload
    bool complete = false, mapped = true;
    std::string error;
};

Outcome read_records(int fd, ReaderOptions options = {}) {
    Outcome o;
    Reader reader(fd, options);
    try {
        while (const Record* r = reader.next()) {
            const auto* h = reinterpret_cast<const std::byte*>(&r->header);
            std::vector<std::byte> bytes(h, h + sizeof r->header);
            bytes.insert(bytes.end(), r->payload.begin(), r->payload.end());
            o.records.push_back(std::move(bytes));
        }
    } catch (const StreamError& e) {
        o.error = e.what();
    }
    o.complete = reader.complete();
    o.mapped = reader.mapped();
    return o;
}

/// Reads the file at `path` as a named file (regular file: detection by pread), or through a pipe fed
/// with its bytes (detection on the first block).
Outcome read_path(const std::string& path, test::ReadPath how, ReaderOptions options = {}) {
    if (how == test::ReadPath::Mapped) {
        const int fd = ::open(path.c_str(), O_RDONLY);
        REQUIRE(fd >= 0);
        Outcome o = read_records(fd, options);
        ::close(fd);
        return o;
    }
    const std::vector<std::byte> bytes = test::read_file(path);
    int fds[2];
    REQUIRE(::pipe(fds) == 0);
    std::thread feeder([&] {
        for (std::size_t done = 0; done < bytes.size();) {
            const ssize_t n = ::write(fds[1], bytes.data() + done, bytes.size() - done);
            if (n <= 0) break;
            done += static_cast<std::size_t>(n);
        }
        ::close(fds[1]);
    });
    Outcome o = read_records(fds[0], options);
    ::close(fds[0]);
    feeder.join();
    return o;
}

std::string reference_script() {
    return std::string(SLAMFUSE_SOURCE_DIR) + "/tests/stream/reference_compressed.py";
}

} // namespace

TEST_CASE("compression by name and by the first bytes (the formats' magic, and files of the system tools)") {
    CHECK(compression_of_path("a/b.slf.gz") == Compression::Gzip);
    CHECK(compression_of_path("b.slf.xz") == Compression::Xz);
    CHECK(compression_of_path("b.slf.zst") == Compression::Zstd);
    CHECK(compression_of_path("b.slf") == Compression::None);
    CHECK(compression_of_path("b.gzip") == Compression::None);
    CHECK(parse_compression("zstd") == Compression::Zstd);
    CHECK(parse_compression("none") == Compression::None);
    CHECK_FALSE(parse_compression("bzip2"));
    CHECK(compression_name(Compression::Xz) == "xz");

    const unsigned char slf[] = {0x89, 'S', 'L', 'F', '\r', '\n'};
    CHECK(compression_of_magic(std::as_bytes(std::span(slf))) == Compression::None);
    CHECK(compression_of_magic({}) == Compression::None);
    const std::string dir = test::temp_dir();
    for (const Format& f : kFormats) {
        CAPTURE(f.name);
        const test::Run r =
            test::sh("printf 'some bytes' | " + std::string(f.name) + " -c > '" + dir + "/x'");
        REQUIRE(r.exit_code == 0);
        const auto bytes = test::read_file(dir + "/x");
        CHECK(compression_of_magic(bytes) == f.compression);
        CHECK(compression_of_magic(std::span(bytes).first(2)) ==
              (f.compression == Compression::Gzip ? Compression::Gzip : Compression::None));
    }
}

TEST_CASE("a compressed stream is what the system tool decompresses to the plain stream's bytes") {
    const std::vector<std::byte> plain = test::sample_bytes(kSpec);
    for (const Format& f : kFormats) {
        CAPTURE(f.name);
        const std::string path = write_compressed(f);
        const test::Run r = test::sh(std::string(f.name) + " -dc '" + path + "'");
        REQUIRE(r.exit_code == 0);
        CHECK(bytes_of(r.out) == plain);
        CHECK(test::read_file(path).size() < plain.size());
    }
}

TEST_CASE("a compressed stream reads back record for record, byte-identical, as a file and as a pipe") {
    const std::string plain_path = test::temp_dir() + "/plain.slf";
    test::write_file(plain_path, test::sample_bytes(kSpec));
    const Outcome plain = read_path(plain_path, test::ReadPath::Mapped);
    REQUIRE(plain.complete);
    REQUIRE(plain.mapped); // the plain file keeps its mapping
    REQUIRE(plain.records.size() == test::sample_records(kSpec));
    for (const Format& f : kFormats) {
        const std::string path = write_compressed(f);
        for (auto how : test::kReadPaths) {
            CAPTURE(f.name);
            CAPTURE(test::name(how));
            ReaderOptions small; // records straddle the decompressed blocks
            small.block_size = 4096;
            for (const ReaderOptions& options : {ReaderOptions{}, small}) {
                const Outcome o = read_path(path, how, options);
                CHECK(o.error == "");
                CHECK(o.complete);
                CHECK_FALSE(o.mapped);
                CHECK(o.records == plain.records);
            }
        }
    }
}

TEST_CASE("a cut compressed stream gives every whole record before the cut, then a truncation error") {
    const std::string dir = test::temp_dir();
    for (const Format& f : kFormats) {
        const std::string path = write_compressed(f);
        const std::vector<std::byte> whole = test::read_file(path);
        std::vector<std::size_t> cuts{8, 20, whole.size() - 1, whole.size() - 4};
        for (int tenth = 1; tenth < 10; tenth += 2)
            cuts.push_back(whole.size() * tenth / 10);
        for (std::size_t cut : cuts) {
            const std::string cut_path = dir + "/cut" + f.suffix;
            test::write_file(cut_path, {whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(cut)});
            const test::Run ref =
                test::sh("python3 '" + reference_script() + "' " + f.name + " '" + cut_path + "'");
            REQUIRE(ref.exit_code == 0);
            std::size_t expected = 0, decoded = 0;
            std::istringstream(ref.out) >> expected >> decoded;
            for (auto how : test::kReadPaths) {
                CAPTURE(f.name);
                CAPTURE(cut);
                CAPTURE(test::name(how));
                const Outcome o = read_path(cut_path, how);
                CHECK_FALSE(o.complete);
                CHECK(o.records.size() == expected);
                CHECK(o.error.find("truncated") != std::string::npos);
                // The compressed data were cut: the message says so.
                CHECK(o.error.find(std::string(f.name) + " data") != std::string::npos);
            }
        }
    }
}

TEST_CASE("a failed stage's compressed output is whole compressed data holding every record written") {
    for (const Format& f : kFormats) {
        CAPTURE(f.name);
        const std::string path = write_compressed(f, /*finish=*/false);
        const test::Run r = test::sh(std::string(f.name) + " -dc '" + path + "'");
        REQUIRE(r.exit_code == 0); // the compressor's trailer went out
        CHECK(bytes_of(r.out) == test::sample_bytes(kSpec, false));
        const Outcome o = read_path(path, test::ReadPath::Mapped);
        CHECK(o.records.size() == test::sample_records(kSpec));
        CHECK(o.error.find("truncated stream") != std::string::npos);
        CHECK(o.error.find("data end early") == std::string::npos); // the stream was cut, not the file
    }
}

TEST_CASE("corrupt compressed data is a clear error after the records before it") {
    ReaderOptions verify;
    verify.verify_payload_crc = true;
    const std::string dir = test::temp_dir();
    for (const Format& f : kFormats) {
        const std::string path = write_compressed(f);
        const std::vector<std::byte> whole = test::read_file(path);
        for (int at : {3, 5, 7}) {
            auto bytes = whole;
            bytes[bytes.size() * static_cast<std::size_t>(at) / 10] ^= std::byte{0x5A};
            const std::string bad = dir + "/bad" + f.suffix;
            test::write_file(bad, bytes);
            for (auto how : test::kReadPaths) {
                CAPTURE(f.name);
                CAPTURE(at);
                CAPTURE(test::name(how));
                const Outcome o = read_path(bad, how, verify);
                CHECK_FALSE(o.complete);
                CHECK(o.records.size() < test::sample_records(kSpec));
                // The codec finds it, or (zstd writes no checksum) the records' own CRCs do.
                CHECK(o.error.find("corrupt") != std::string::npos);
            }
        }
    }
    // Compressed data that are not a stream at all.
    const std::string text = dir + "/text.gz";
    REQUIRE(test::sh("echo 'not a stream' | gzip -c > '" + text + "'").exit_code == 0);
    CHECK(read_path(text, test::ReadPath::Mapped).error.find("bad magic") != std::string::npos);
}
