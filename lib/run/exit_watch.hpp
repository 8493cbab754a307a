#pragma once
// Notice a child process's end the moment it happens, whatever the caller is waiting for (an answer on a
// pipe that something else still holds open, an open() of a FIFO): a thread waits for it without reaping
// it, so ChildProcess::wait still gets its status.
#include <functional>
#include <sys/types.h>
#include <thread>

namespace slamfuse::run {

class ExitWatch {
  public:
    /// Calls `on_exit` on its own thread once `pid` (a child of this process) has ended.
    ExitWatch(pid_t pid, std::function<void()> on_exit);
    /// Joins the thread: the child must have ended by then (kill it first).
    ~ExitWatch();
    ExitWatch(const ExitWatch&) = delete;
    ExitWatch& operator=(const ExitWatch&) = delete;

  private:
    std::thread thread_;
};

} // namespace slamfuse::run
