#include "cli/cli.hpp"
#include "stream/error.hpp"
#include "support.hpp"

#include <algorithm>
#include <doctest/doctest.h>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <vector>

using namespace slamfuse;

TEST_CASE("every kind of error maps to its documented exit code") {
    CHECK(cli::run("t", [] { return 0; }) == 0);
    CHECK(cli::run("t", [] { return 5; }) == 5);
    CHECK(cli::run("t", []() -> int { throw UsageError("bad flag"); }) == 2);
    CHECK(cli::run("t", []() -> int { throw stream::StreamError("truncated", 128); }) == 3);
    CHECK(cli::run("t", []() -> int { throw Failure("no such dataset"); }) == 1);
    CHECK(cli::run("t", []() -> int { throw Failure("crashed", 4); }) == 4);
    CHECK(cli::run("t", []() -> int { throw std::runtime_error("anything"); }) == 1);
    CHECK(cli::run("t", []() -> int { throw stream::BrokenPipe(); }) == 0);
    CHECK(cli::tool_name() == "t");
}

TEST_CASE("inputs and outputs: '-' is the standard stream, files are opened, missing files are failures") {
    CHECK(cli::open_input("-", true) == STDIN_FILENO);
    CHECK(cli::Output("-", true).fd() == STDOUT_FILENO);
    CHECK_THROWS_AS(cli::open_input("/nonexistent/stream.slf", false), Failure);
    CHECK_THROWS_AS(cli::Output("/nonexistent/dir/out.slf", false), Failure);
}

namespace {
std::vector<std::string> names_in(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}
std::string text_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}
void put(int fd, const std::string& text) {
    REQUIRE(::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()));
}
} // namespace

TEST_CASE("an output file appears under its name only when committed; before, a hidden temporary beside it") {
    const std::string dir = test::temp_dir() + "/outputs";
    std::filesystem::create_directories(dir);
    const std::string path = dir + "/out.slf";
    {
        cli::Output out(path, false);
        put(out.fd(), "first");
        const auto names = names_in(dir);
        REQUIRE(names.size() == 1);
        // .out.slf.tmp-PID-RANDOM: hidden, beside the target, named after this process
        CHECK(names[0].rfind(".out.slf.tmp-" + std::to_string(::getpid()) + "-", 0) == 0);
        out.commit();
        CHECK(names_in(dir) == std::vector<std::string>{"out.slf"});
    }
    CHECK(text_of(path) == "first");
    { // not committed (the tool stopped without finishing): nothing changes, nothing is left
        cli::Output out(path, false);
        put(out.fd(), "second, unfinished");
    }
    CHECK(names_in(dir) == std::vector<std::string>{"out.slf"});
    CHECK(text_of(path) == "first");
    // an error while writing: what was written goes out under the name, as through a pipe
    CHECK_THROWS_AS(
        [&] {
            cli::Output out(path, false);
            put(out.fd(), "third, failed");
            throw Failure("the dataset ended early");
        }(),
        Failure);
    CHECK(names_in(dir) == std::vector<std::string>{"out.slf"});
    CHECK(text_of(path) == "third, failed");
}

TEST_CASE(
    "stream::write_file replaces a file whole, and a failed write leaves the old one and no temporary") {
    const std::string dir = test::temp_dir() + "/write-file";
    std::filesystem::create_directories(dir);
    stream::write_file(dir + "/a.txt", "one\n");
    stream::write_file(dir + "/a.txt", "two\n");
    CHECK(text_of(dir + "/a.txt") == "two\n");
    CHECK(names_in(dir) == std::vector<std::string>{"a.txt"});
    const std::string missing = dir + "/no-such-folder/b.txt";
    CHECK_THROWS_WITH_AS(stream::write_file(missing, "x"),
                         doctest::Contains(("cannot create " + missing).c_str()), std::system_error);
}

TEST_CASE("an output that is a FIFO or a device is written in place, never renamed over") {
    const std::string dir = test::temp_dir() + "/in-place";
    std::filesystem::create_directories(dir);
    const std::string fifo = dir + "/pipe";
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const int reader = ::open(fifo.c_str(), O_RDONLY | O_NONBLOCK); // so that the writer's open returns
    REQUIRE(reader >= 0);
    {
        cli::Output out(fifo, false);
        put(out.fd(), "through the pipe");
        out.commit();
    }
    char got[64] = {};
    CHECK(::read(reader, got, sizeof got - 1) == 16);
    ::close(reader);
    CHECK(std::string(got) == "through the pipe");
    CHECK(std::filesystem::is_fifo(fifo));
    CHECK(names_in(dir) == std::vector<std::string>{"pipe"}); // no temporary beside it
    // A character device: /dev/full refuses every write with ENOSPC and stays a device.
    CHECK_THROWS_WITH_AS(stream::write_file("/dev/full", "x"), doctest::Contains("cannot write /dev/full"),
                         std::system_error);
    CHECK(std::filesystem::is_character_file("/dev/full"));
}

TEST_CASE("provenance names the tool, its version and its arguments") {
    cli::run("slam-test", [] { return 0; });
    char a0[] = "slam-test", a1[] = "-c", a2[] = "blur.json";
    char* argv[] = {a0, a1, a2};
    const auto p = cli::provenance(3, argv);
    CHECK(p.tool == "slam-test");
    CHECK(p.args == std::vector<std::string>{"-c", "blur.json"});
    CHECK(p.version.find('.') != std::string::npos);
    CHECK(p.started_utc.empty()); // reproducible: no wall-clock time
    ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
    CHECK(cli::provenance(3, argv).started_utc == "2023-11-14T22:13:20Z"); // date -u -d @1700000000
    ::unsetenv("SOURCE_DATE_EPOCH");
}
