#include "cli/cli.hpp"
#include "stream/error.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <stdexcept>
#include <unistd.h>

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
    CHECK(cli::open_output("-", true) == STDOUT_FILENO);
    CHECK_THROWS_AS(cli::open_input("/nonexistent/stream.slf", false), Failure);
    CHECK_THROWS_AS(cli::open_output("/nonexistent/dir/out.slf", false), Failure);
    const std::string path = test::temp_dir() + "/out.slf";
    const int fd = cli::open_output(path, false);
    CHECK(fd > 2);
    ::close(fd);
    const int in = cli::open_input(path, false);
    CHECK(in > 2);
    ::close(in);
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
