#include "cli/interrupt.hpp"

#include <csignal>
#include <fcntl.h>
#include <map>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace slamfuse::cli {
namespace {

constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};

struct Registry {
    std::mutex mutex;
    std::map<unsigned long, std::function<void()>> cleanups; // by id: the newest last
    unsigned long next = 0;
    int pipe[2] = {-1, -1};
};

Registry& registry() {
    static Registry* r = new Registry; // never destroyed: the signal thread may use it at exit
    return *r;
}

extern "C" void on_signal(int signal) {
    const unsigned char byte = static_cast<unsigned char>(signal);
    [[maybe_unused]] const ssize_t n = ::write(registry().pipe[1], &byte, 1); // async-signal-safe
}

/// The handler only writes the signal's number to a pipe; this thread does the work.
void clean_up_and_die() {
    unsigned char byte = 0;
    while (::read(registry().pipe[0], &byte, 1) != 1) {
    }
    {
        const std::lock_guard lock(registry().mutex);
        for (auto it = registry().cleanups.rbegin(); it != registry().cleanups.rend(); ++it) {
            try {
                it->second();
            } catch (...) {
            }
        }
        std::signal(byte, SIG_DFL);
        sigset_t set;
        sigemptyset(&set);
        sigaddset(&set, byte);
        pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
        ::raise(byte);
    }
    ::_exit(128 + byte);
}

void install() {
    Registry& r = registry();
    if (::pipe2(r.pipe, O_CLOEXEC) != 0) return; // no handlers: the default actions stay
    std::thread(clean_up_and_die).detach();
    struct sigaction action {};
    action.sa_handler = on_signal;
    sigemptyset(&action.sa_mask);
    for (const int s :
         kSignals) { // a signal ignored by whoever started us (nohup, a background job) stays so
        struct sigaction old {};
        if (sigaction(s, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
        sigaction(s, &action, nullptr);
    }
}

} // namespace

InterruptCleanup::InterruptCleanup(std::function<void()> cleanup) {
    static std::once_flag installed;
    std::call_once(installed, install);
    const std::lock_guard lock(registry().mutex);
    id_ = registry().next++;
    registry().cleanups.emplace(id_, std::move(cleanup));
}

InterruptCleanup::~InterruptCleanup() {
    const std::lock_guard lock(registry().mutex);
    registry().cleanups.erase(id_);
}

} // namespace slamfuse::cli
