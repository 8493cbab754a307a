#pragma once
// Behaviour every slamfuse tool shares: errors, exit codes, terminal guards, inputs and outputs.
#include "cli/interrupt.hpp"
#include "errors/errors.hpp"
#include "stream/compression.hpp"
#include "stream/output_file.hpp"
#include "stream/records.hpp"

#include <functional>
#include <optional>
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
/// A tool's output: "-" is stdout; else a stream::OutputFile, which appears under its name only at
/// commit(). After an error before, what was written goes to PATH all the same (a stream without its
/// end record, as a pipe would have passed on); an interrupting signal removes it; a SIGKILL leaves only
/// the hidden temporary. A terminal is refused unless `force`. Compressed by `compress` (gzip, xz, zstd,
/// none: --compress), else by the name (`.gz`, `.xz`, `.zst`); a name that says otherwise is a UsageError.
class Output {
  public:
    Output(const std::string& path, bool force, const std::string& compress = {});
    ~Output();
    Output(const Output&) = delete;
    Output& operator=(const Output&) = delete;
    int fd() const { return fd_; }
    /// For the stream::Writer on fd(): WriterOptions::compression.
    stream::Compression compression() const { return compression_; }
    /// Call once the last byte is written (for a stream: after its end record).
    void commit();

  private:
    std::optional<stream::OutputFile> file_;
    std::optional<InterruptCleanup> cleanup_;
    int fd_ = -1;
    stream::Compression compression_ = stream::Compression::None;
    bool committed_ = false;
};

/// Prints "<tool>: warning: <message>" on stderr (after clearing a progress line, progress.hpp).
void warn(const std::string& message);
/// Prints "<tool>: note: <message>" on stderr (likewise).
void note(const std::string& message);

/// The provenance record of this stage: tool, version, arguments; a time only from SOURCE_DATE_EPOCH.
stream::Provenance provenance(int argc, char** argv);

} // namespace slamfuse::cli
