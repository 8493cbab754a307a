#pragma once
// The one place where an error becomes a message and an exit code: every tool's shell (cli::run) and an
// adapter's main (run::adapter_main) go through it.
#include <functional>
#include <string_view>

namespace slamfuse {

/// Runs `body`; an exception it throws is printed once as "<tool>: error: <message>" on stderr and mapped
/// to an exit code: UsageError 2, stream::StreamError 3, Failure its code, anything else 1. A broken pipe
/// downstream (stream::BrokenPipe) ends quietly with 0. SIGPIPE is ignored so that it surfaces as EPIPE.
int report_errors(std::string_view tool, const std::function<int()>& body);

} // namespace slamfuse
