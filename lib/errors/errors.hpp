#pragma once
// The kinds of error every library may raise, with the exit code each maps to (docs/cli.md). They live
// below lib/cli so that no library needs the command-line layer: a tool's shell (cli::run) catches them,
// prints "<tool>: error: <message>" once and exits with the code.
#include <stdexcept>
#include <string>

namespace slamfuse {

/// Exit codes of every tool.
enum Exit : int {
    kOk = 0,
    kFailure = 1,         // the job failed: missing file, bad dataset, failed check
    kUsage = 2,           // bad command line, configuration or parameter
    kCorrupt = 3,         // corrupt or truncated input stream (stream::StreamError)
    kAlgorithmFailed = 4, // slam-run: crashed, hung or threw; the output stream is still complete
    kCannotStart = 5,     // slam-run: adapter, container, image or docker daemon unusable
};

/// Bad command line, configuration or parameter: exit 2.
class UsageError : public std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Any failure with a chosen exit code.
class Failure : public std::runtime_error {
  public:
    Failure(const std::string& what, int code = kFailure) : std::runtime_error(what), code_(code) {}
    int code() const { return code_; }

  private:
    int code_;
};

} // namespace slamfuse
