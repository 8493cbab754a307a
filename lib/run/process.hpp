#pragma once
// A child process with pipes to its stdin and stdout (stderr is shared with ours, so its messages show).
#include <atomic>
#include <string>
#include <sys/types.h>
#include <vector>

namespace slamfuse::run {

class ChildProcess {
  public:
    /// Runs `argv` (argv[0] looked up on PATH) in its own process group. Throws std::system_error.
    explicit ChildProcess(const std::vector<std::string>& argv);
    ~ChildProcess(); // kills and reaps the child if it is still running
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
    /// "exited with status 3", "killed by signal 11 (SEGV)".
    std::string describe_exit();

  private:
    pid_t pid_ = -1;
    int in_ = -1, out_ = -1;
    std::atomic<bool> reaped_{false};
    int status_ = 0;
};

/// The words of a command line, split like a POSIX shell does for plain words and '...'/"..." quotes.
std::vector<std::string> split_command(const std::string& command);

/// Runs a command to completion and captures stdout and stderr (for short docker queries).
struct Captured {
    int status = -1; // exit status, or -1 if it could not run / was killed
    std::string out, err;
};
Captured capture(const std::vector<std::string>& argv);

} // namespace slamfuse::run
