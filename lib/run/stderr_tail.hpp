#pragma once
// A child's stderr, passed through to ours as it comes, with its last lines kept so that a failure
// message can quote them (what a missing library or a crash while loading says).
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <string>
#include <thread>

namespace slamfuse::run {

class StderrTail {
  public:
    /// Drains `fd` (the read end of the child's stderr pipe; taken over and closed) on a thread, writing
    /// every byte on to `sink_fd` (unless -1); keeps the last `max_lines` lines, at most `max_bytes` bytes of
    /// them.
    explicit StderrTail(int fd, int sink_fd = 2, std::size_t max_lines = 20, std::size_t max_bytes = 4096);
    ~StderrTail(); // stops draining, even if the pipe is still open
    StderrTail(const StderrTail&) = delete;
    StderrTail& operator=(const StderrTail&) = delete;

    /// The kept lines joined by " | " (empty if none), once the pipe has ended or `grace` has passed.
    std::string text(std::chrono::milliseconds grace);

  private:
    void drain();
    void keep(const char* data, std::size_t size);

    int fd_, sink_fd_;
    int stop_[2] = {-1, -1}; // a pipe that wakes the thread when we go
    std::size_t max_lines_, max_bytes_;
    std::mutex mutex_;
    std::condition_variable ended_cv_;
    bool ended_ = false;
    std::string tail_;
    std::thread thread_;
};

/// `text` with a label, for a failure message: "; its stderr: ..." or nothing.
std::string stderr_clause(const std::string& text);

} // namespace slamfuse::run
