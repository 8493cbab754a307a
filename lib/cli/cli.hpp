#pragma once
// Behaviour every slamfuse tool shares: errors, exit codes, terminal guards, inputs and outputs.
#include "errors/errors.hpp"
#include "stream/records.hpp"

#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace slamfuse::cli {

// The error kinds and exit codes (UsageError, Failure, kUsage, ...) are in errors/errors.hpp.

/// Runs a tool's body through report_errors (errors/report.hpp: one error line, its exit code) and
/// remembers the tool's name for warnings and notes.
int run(std::string_view tool, const std::function<int()>& body);

/// The tool name that run() was given, for messages.
std::string_view tool_name();

/// "-" is stdin; else the file is opened. A terminal is refused unless `force`.
int open_input(const std::string& path, bool force);
/// "-" is stdout; else the file is created. A terminal is refused unless `force`.
int open_output(const std::string& path, bool force);

/// Prints "<tool>: warning: <message>" on stderr.
void warn(const std::string& message);
/// Prints "<tool>: note: <message>" on stderr.
void note(const std::string& message);

/// The provenance record of this stage: tool, version, arguments; a time only from SOURCE_DATE_EPOCH.
stream::Provenance provenance(int argc, char** argv);

/// A one-line progress indicator on stderr, only when stderr is a terminal; at most 5 updates/s.
class Progress {
  public:
    explicit Progress(std::string label, std::uint64_t total = 0);
    ~Progress();
    void update(std::uint64_t done);
    void finish();

  private:
    std::string label_;
    std::uint64_t total_;
    bool enabled_;
    double started_, last_ = 0;
    bool shown_ = false;
};

} // namespace slamfuse::cli
