#include "run/process.hpp"

#include <doctest/doctest.h>
#include <unistd.h>

using namespace slamfuse;

TEST_CASE("process: command lines split like a shell's plain words and quotes") {
    using V = std::vector<std::string>;
    CHECK(run::split_command("slam-adapter gt") == V{"slam-adapter", "gt"});
    CHECK(run::split_command("  a   'b c'  \"d e\"f g\\ h ") == V{"a", "b c", "d ef", "g h"});
    CHECK(run::split_command("x ''") == V{"x", ""});
    CHECK(run::split_command("").empty());
    CHECK_THROWS_AS(run::split_command("a 'b"), std::invalid_argument);
}

TEST_CASE("process: exit status and signals are described") {
    {
        run::ChildProcess p({"sh", "-c", "exit 3"});
        CHECK(p.describe_exit() == "exited with status 3");
    }
    {
        run::ChildProcess p({"sh", "-c", "kill -SEGV $$"});
        CHECK(p.describe_exit() == "killed by signal 11 (SIGSEGV)");
    }
    {
        run::ChildProcess p({"sleep", "30"});
        p.kill();
        CHECK(p.describe_exit() == "killed by signal 9 (SIGKILL)");
    }
    CHECK_THROWS_AS(run::ChildProcess({"/nonexistent/program"}), std::system_error);
}

TEST_CASE("process: a child's stdin and stdout are pipes") {
    run::ChildProcess p({"tr", "a-z", "A-Z"});
    REQUIRE(::write(p.stdin_fd(), "abc", 3) == 3);
    p.close_stdin();
    char buf[8] = {};
    CHECK(::read(p.stdout_fd(), buf, sizeof buf) == 3);
    CHECK(std::string(buf) == "ABC");
    CHECK(p.describe_exit() == "exited with status 0");
    const run::Captured c = run::capture({"sh", "-c", "echo out; echo err >&2; exit 4"});
    CHECK(c.status == 4);
    CHECK(c.out == "out\n");
    CHECK(c.err == "err\n");
}
