// The frames of a stream file from its record headers (a progress line's total), against the sample
// stream's frame count, which it has by construction.
#include "sample_streams.hpp"
#include "stream/frame_count.hpp"
#include "stream/writer.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <unistd.h>

using namespace slamfuse;

namespace {

int open_sample(const std::string& name, const test::SampleSpec& spec, bool finish) {
    const std::string path = test::temp_dir() + "/" + name;
    test::write_file(path, test::sample_bytes(spec, finish));
    return ::open(path.c_str(), O_RDONLY);
}

} // namespace

TEST_CASE("count_frames: a stream file's frames from its headers (the offset stays) and none for a pipe") {
    test::SampleSpec spec;
    spec.frames = 37;
    const int fd = open_sample("frames.slf", spec, true);
    REQUIRE(fd >= 0);
    CHECK(stream::count_frames(fd) == std::optional<std::uint64_t>(37));
    CHECK(::lseek(fd, 0, SEEK_CUR) == 0);
    ::close(fd);

    const int cut = open_sample("cut.slf", spec, false); // no end record: not a complete stream
    CHECK_FALSE(stream::count_frames(cut).has_value());
    ::close(cut);

    int pipe_fds[2];
    REQUIRE(::pipe(pipe_fds) == 0);
    CHECK_FALSE(stream::count_frames(pipe_fds[0]).has_value());
    ::close(pipe_fds[0]);
    ::close(pipe_fds[1]);
}

TEST_CASE("FrameCounter: a frame starts at a data record whose frame id is above every earlier one") {
    using stream::RecordType;
    stream::FrameCounter c;
    const auto data = static_cast<std::uint32_t>(RecordType::Image);
    CHECK_FALSE(c.add(static_cast<std::uint32_t>(RecordType::SensorInfo), stream::kNoFrame));
    CHECK(c.add(data, 0));
    CHECK_FALSE(c.add(static_cast<std::uint32_t>(RecordType::PointCloud), 0)); // the same frame
    CHECK_FALSE(c.add(static_cast<std::uint32_t>(RecordType::Timing), 1));     // not sensor data
    CHECK(c.add(data, 5));                                                     // ids may skip
    CHECK_FALSE(c.add(data, 3));                                               // nor go back
    CHECK(c.frames() == 2);
}
