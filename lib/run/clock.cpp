#include "run/clock.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <sys/resource.h>

namespace slamfuse::run {

std::int64_t wall_now_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

std::int64_t cpu_now_ns() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return std::int64_t{ts.tv_sec} * 1'000'000'000 + ts.tv_nsec;
}

std::int64_t peak_rss_bytes() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return std::int64_t{usage.ru_maxrss} * 1024; // Linux reports KiB
}

stream::Timing Stopwatch::elapsed() const {
    const std::int64_t wall = wall_now_ns(), cpu = cpu_now_ns();
    return {wall - wall0, cpu - cpu0, 0, peak_rss_bytes()};
}

void accumulate(stream::Timing& a, const stream::Timing& b) {
    a.wall_ns += b.wall_ns;
    a.cpu_ns += b.cpu_ns;
    a.transport_ns += b.transport_ns;
    a.peak_rss_bytes = std::max(a.peak_rss_bytes, b.peak_rss_bytes);
}

} // namespace slamfuse::run
