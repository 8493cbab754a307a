#include "run/exit_watch.hpp"

#include <cerrno>
#include <sys/wait.h>

namespace slamfuse::run {

ExitWatch::ExitWatch(pid_t pid, std::function<void()> on_exit)
    : thread_([pid, on_exit = std::move(on_exit)] {
          siginfo_t info{};
          // WNOWAIT leaves the child to be reaped by its owner; ECHILD: it already was.
          while (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOWAIT) != 0 && errno == EINTR) {
          }
          on_exit();
      }) {}

ExitWatch::~ExitWatch() {
    thread_.join();
}

} // namespace slamfuse::run
