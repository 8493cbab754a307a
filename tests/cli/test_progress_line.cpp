// The progress line's bytes (forced on, stderr into a file): drawn at once, then not more often than every
// 0.1 s; a warning clears it first and the next update draws again; finish() ends it with the final count;
// destroyed unfinished (an error on its way), it is cleared.
#include "cli/cli.hpp"
#include "cli/progress.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace slamfuse;

namespace {

/// What `body` writes on stderr.
template <class Body> std::string stderr_of(Body body) {
    const std::string path = test::temp_dir() + "/stderr.txt";
    std::fflush(stderr);
    const int saved = ::dup(STDERR_FILENO), file = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(file, STDERR_FILENO);
    body();
    std::fflush(stderr);
    ::dup2(saved, STDERR_FILENO);
    ::close(saved);
    ::close(file);
    std::ostringstream text;
    text << std::ifstream(path).rdbuf();
    return text.str();
}

} // namespace

TEST_CASE("progress line: first drawing at once then rate-limited and a warning clears it") {
    cli::run("t", [] { return 0; }); // the tool name of the messages
    const std::string text = stderr_of([] {
        cli::Progress p(true, 50);
        p.update(1);          // drawn at once
        p.update(2);          // within 0.1 s: not drawn
        cli::warn("careful"); // clears the line, then the warning
        p.update(3);          // drawn at once again
        p.finish();           // the final count, and a newline
        p.update(4);          // nothing after finish()
    });
    CHECK(text == "\rt: 1/50 frames (2%)\033[K\r\033[Kt: warning: careful\n\rt: 3/50 frames (6%)\033[K"
                  "\rt: 3/50 frames in 0 s\033[K\n");
}

TEST_CASE("progress line: off draws nothing and an unfinished line is cleared when it is destroyed") {
    cli::run("t", [] { return 0; });
    CHECK(stderr_of([] {
              cli::Progress p(false, 10);
              p.update(1);
              p.finish();
          }) == "");
    CHECK(stderr_of([] {
              cli::Progress p(true);
              p.update(7);
          }) == "\rt: 7 frames\033[K\r\033[K");
}
