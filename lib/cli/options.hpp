#pragma once
// CLI11 glue shared by the tools: --help/--version and parse errors printed the slamfuse way.
#include "cli/cli.hpp"

#include <CLI/CLI.hpp>
#include <memory>

namespace slamfuse::cli {

/// Options of every stream-reading or stream-writing tool.
struct StreamOptions {
    std::string input = "-";
    std::string output = "-";
    std::string compress; // --compress: gzip, xz, zstd or none; empty = by the output's name
    bool force = false;
    bool quiet = false; // no progress line
};

/// An app with the tool's description and --version.
std::unique_ptr<CLI::App> make_app(const std::string& description);
void add_input(CLI::App& app, StreamOptions& options);
void add_output(CLI::App& app, StreamOptions& options);
/// -q/--quiet, for a tool that draws a progress line (progress.hpp).
void add_quiet(CLI::App& app, StreamOptions& options);

/// Parses; help and version print to stdout and return 0 through `exit`; errors throw UsageError.
/// Returns true when the tool should go on.
bool parse(CLI::App& app, int argc, char** argv, int& exit_code);

} // namespace slamfuse::cli
