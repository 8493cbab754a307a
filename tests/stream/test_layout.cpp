// Alignment and zero copy: what lets a mapped stream be used in place.
#include "read_paths.hpp"
#include "sample_streams.hpp"
#include "stream/writer.hpp"

#include <cstring>
#include <doctest/doctest.h>

using namespace slamfuse;
using namespace slamfuse::stream;

TEST_CASE("every record and payload starts on a 64-byte boundary, on both paths") {
    const test::SampleSpec spec{3, 13, 7, 5, 3, 100'000'000}; // odd sizes: payloads need padding
    const auto bytes = test::sample_bytes(spec);
    CHECK(bytes.size() % 64 == 0);
    for (auto offset : test::record_offsets(bytes))
        CHECK(offset % 64 == 0);
    for (auto path : test::kReadPaths) {
        CAPTURE(test::name(path));
        test::with_reader(bytes, path, [](Reader& reader) {
            while (const Record* r = reader.next()) {
                CHECK(r->offset % 64 == 0);
                CHECK(reinterpret_cast<std::uintptr_t>(r->payload.data()) % 64 == 0);
            }
        });
    }
}

TEST_CASE("a mapped stream hands out views into the mapping that stay valid") {
    const test::SampleSpec spec{4, 32, 16, 50, 2, 100'000'000};
    const auto bytes = test::sample_bytes(spec);
    test::with_reader(bytes, test::ReadPath::Mapped, [&](Reader& reader) {
        std::vector<Image> images;
        std::vector<std::uint64_t> offsets;
        while (const Record* r = reader.next())
            if (r->type() == RecordType::Image) {
                images.push_back(decode<Image>(*r));
                offsets.push_back(r->offset);
            }
        REQUIRE(images.size() == spec.frames);
        for (std::uint32_t f = 0; f < spec.frames; ++f) {
            // The pixels of every frame are still readable after the reader moved on: they are the file's
            // bytes.
            CHECK(std::memcmp(images[f].data, bytes.data() + offsets[f] + 128, images[f].data_size()) == 0);
            for (std::uint32_t y = 0; y < spec.height; ++y)
                for (std::uint32_t x = 0; x < spec.width; ++x)
                    CHECK(images[f].data[y * images[f].stride + x] == test::sample_pixel(f, x, y));
        }
    });
}

TEST_CASE("a regular file read from a non-zero offset is mapped from there") {
    const auto bytes = test::sample_bytes(test::SampleSpec{});
    std::vector<std::byte> prefixed(128 + bytes.size(), std::byte{0x55});
    std::copy(bytes.begin(), bytes.end(), prefixed.begin() + 128);
    const std::string file = test::temp_dir() + "/prefixed.slf";
    test::write_file(file, prefixed);
    const int fd = ::open(file.c_str(), O_RDONLY);
    REQUIRE(::lseek(fd, 128, SEEK_SET) == 128);
    {
        Reader reader(fd);
        CHECK(reader.mapped());
        std::uint64_t n = 0;
        while (reader.next())
            ++n;
        CHECK(n == test::sample_records(test::SampleSpec{}));
    }
    // The descriptor is left just past the stream, as a reading tool would leave it.
    CHECK(::lseek(fd, 0, SEEK_CUR) == static_cast<off_t>(prefixed.size()));
    ::close(fd);
}

TEST_CASE("a large record arriving in small pieces through a pipe is reassembled") {
    const test::SampleSpec spec{2, 1242, 375, 120'000, 10, 100'000'000}; // KITTI-sized image and scan
    const auto bytes = test::sample_bytes(spec);
    test::with_reader(bytes, test::ReadPath::Pipe, [&](Reader& reader) {
        std::uint32_t clouds = 0;
        while (const Record* r = reader.next())
            if (r->type() == RecordType::PointCloud) {
                const auto cloud = decode<PointCloud>(*r);
                REQUIRE(cloud.points.size() == spec.points);
                CHECK(cloud.points[119'999] == test::sample_point(clouds, 119'999));
                ++clouds;
            }
        CHECK(clouds == 2);
        CHECK(reader.complete());
    });
}
