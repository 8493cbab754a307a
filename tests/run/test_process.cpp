#include "run/process.hpp"

#include <atomic>
#include <chrono>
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

TEST_CASE("process: a docker exec client's status 128 + N is read as signal N inside the container") {
    {
        run::ChildProcess p({"sh", "-c", "exit 139"}); // what `docker exec` exits with after a SIGSEGV inside
        CHECK(p.describe_exit(true) ==
              "killed by signal 11 (SIGSEGV) inside the container (docker exec's status 139)");
    }
    {
        run::ChildProcess p({"sh", "-c", "exit 139"}); // a local program's own status stays its own
        CHECK(p.describe_exit() == "exited with status 139");
    }
    {
        run::ChildProcess p({"sh", "-c", "exit 126"}); // docker exec: the program could not be executed
        CHECK(p.describe_exit(true) == "exited with status 126");
    }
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

TEST_CASE("process: the last lines of a child's stderr are kept, and its end is noticed at once") {
    std::atomic<bool> told{false};
    // The helper `sleep` holds the pipes open; the child's end kills it with the rest of its group.
    run::ChildProcess p({"sh", "-c", "sleep 30 & printf 'a\\nb\\nc' >&2; exit 3"},
                        {.keep_stderr = true, .on_exit = [&] { told = true; }, .stderr_sink = -1});
    const auto t0 = std::chrono::steady_clock::now();
    char c = 0;
    CHECK(::read(p.stdout_fd(), &c, 1) == 0); // the end of its output, not 30 s later
    CHECK(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(10));
    CHECK(p.stderr_tail() == "a | b | c");
    CHECK(p.describe_exit() == "exited with status 3");
    p.end();
    CHECK(told);
    CHECK(p.exited());
}

TEST_CASE("process: the stderr tail keeps 20 lines and 4 KiB at most") {
    run::ChildProcess lines({"sh", "-c", "seq 1 50 >&2"},
                            {.keep_stderr = true, .on_exit = {}, .stderr_sink = -1});
    lines.wait();
    std::string expected = "31";
    for (int i = 32; i <= 50; ++i)
        expected += " | " + std::to_string(i);
    CHECK(lines.stderr_tail() == expected);
    run::ChildProcess bytes({"sh", "-c", "head -c 10000 /dev/zero | tr '\\0' x >&2"},
                            {.keep_stderr = true, .on_exit = {}, .stderr_sink = -1});
    bytes.wait();
    CHECK(bytes.stderr_tail() == std::string(4096, 'x'));
}
