#pragma once
// Clean-up when a tool is interrupted (SIGINT, SIGTERM, SIGHUP), where destructors would not run.
#include <functional>

namespace slamfuse::cli {

/// While it lives, an interrupting signal runs `cleanup` (on a thread of its own, the newest guard's
/// first) and then ends the process by that signal, as the default action would. The first guard
/// installs the handlers; SIGKILL cannot be caught (see docs/cli.md for what it leaves).
class InterruptCleanup {
  public:
    explicit InterruptCleanup(std::function<void()> cleanup);
    ~InterruptCleanup();
    InterruptCleanup(const InterruptCleanup&) = delete;
    InterruptCleanup& operator=(const InterruptCleanup&) = delete;

  private:
    unsigned long id_;
};

} // namespace slamfuse::cli
