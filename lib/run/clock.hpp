#pragma once
// Clocks for per-frame timing: wall time (steady), CPU time of the whole process (so an algorithm's own
// threads count), and the process's peak resident set.
#include "stream/records.hpp"

#include <cstdint>

namespace slamfuse::run {

std::int64_t wall_now_ns();
std::int64_t cpu_now_ns();
/// getrusage(RUSAGE_SELF).ru_maxrss in bytes.
std::int64_t peak_rss_bytes();

/// Measures one call: construct just before it, read after it.
struct Stopwatch {
    std::int64_t wall0 = wall_now_ns();
    std::int64_t cpu0 = cpu_now_ns();
    /// Wall and CPU time since construction, and the peak RSS now; transport stays 0.
    stream::Timing elapsed() const;
};

/// Adds b's times to a; the peak RSS is the larger one.
void accumulate(stream::Timing& a, const stream::Timing& b);

} // namespace slamfuse::run
