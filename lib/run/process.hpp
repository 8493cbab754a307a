#pragma once
// A child process with pipes to its stdin and stdout (stderr is shared with ours, so its messages show,
// and optionally its last lines are kept for a failure message).
#include "run/exit_watch.hpp"
#include "run/stderr_tail.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <sys/types.h>
#include <vector>

namespace slamfuse::run {

struct ChildOptions {
    bool keep_stderr = false;      // pass its stderr through a StderrTail (else it is ours)
    std::function<void()> on_exit; // called on a thread of its own the moment the child ends
    int stderr_sink = 2;           // where a kept stderr is passed through to; -1: nowhere
};

class ChildProcess {
  public:
    /// Runs `argv` (argv[0] looked up on PATH) in its own process group. When the child ends, the rest of
    /// its group is killed (helpers it left behind would hold its pipes open), then `on_exit` is called.
    /// Throws std::system_error.
    explicit ChildProcess(const std::vector<std::string>& argv, ChildOptions options = {});
    ~ChildProcess(); // end()
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    int stdin_fd() const { return in_; }
    int stdout_fd() const { return out_; }
    pid_t pid() const { return pid_; }
    /// Close our end of its stdin (it sees end of file).
    void close_stdin();
    /// SIGKILL to the whole process group. Safe to call from another thread.
    void kill();
    /// Waits for the exit and returns the raw wait status (once; later calls return the same).
    int wait();
    /// "exited with status 3", "killed by signal 11 (SIGSEGV)". `relayed`: the child is a `docker exec`
    /// client, which exits with 128 + N when the process inside is killed by signal N: said as such.
    std::string describe_exit(bool relayed = false);
    /// Whether it has ended (without waiting; it may not be reaped yet).
    bool exited() const { return exited_; }
    /// Its last stderr lines joined by " | ", once its stderr has ended or `grace` has passed ("" unless
    /// keep_stderr).
    std::string stderr_tail(std::chrono::milliseconds grace = std::chrono::seconds(1));
    /// Kills it if it still runs, reaps it, and returns once on_exit has returned.
    void end();

  private:
    pid_t pid_ = -1;
    int in_ = -1, out_ = -1;
    std::atomic<bool> reaped_{false}, exited_{false};
    int status_ = 0;
    std::unique_ptr<StderrTail> stderr_;
    std::unique_ptr<ExitWatch> watch_;
};

/// The words of a command line, split like a POSIX shell does for plain words and '...'/"..." quotes.
std::vector<std::string> split_command(const std::string& command);

/// Starts `argv` in a session of its own (so that it outlives us, and signals to our process group
/// miss it), stdin from `in`, stdout and stderr to /dev/null; the caller reaps it. Throws
/// std::system_error.
pid_t spawn_detached(const std::vector<std::string>& argv, int in);

/// Runs a command to completion and captures stdout and stderr (for short docker queries).
struct Captured {
    int status = -1; // exit status, or -1 if it could not run / was killed
    std::string out, err;
};
Captured capture(const std::vector<std::string>& argv);

} // namespace slamfuse::run
