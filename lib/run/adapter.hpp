#pragma once
// The adapter side of the protocol (docs/adapter-protocol.md): serves one algorithm written against
// algorithm::Algorithm over a pair of file descriptors. A wrapper around an external SLAM library needs only
// to register its algorithm and call adapter_main() from main (tools/slam-adapter/main.cpp is the whole
// program; examples/adapter/ builds one out of tree against the installed package).
#include <string>
#include <string_view>

namespace slamfuse::run {

/// Reads slam-run's stream from `in_fd` and answers on `out_fd` until the end record. `algorithm`: the
/// algorithm to serve; empty: the one slam-run asks for. Returns the exit code: 0, kUsage (2) when it
/// refused the request (unknown algorithm or parameter), kAlgorithmFailed (4) when the algorithm threw.
/// A request of another protocol version is answered with this side's version, then refused (exit 2).
int serve(int in_fd, int out_fd, const std::string& algorithm = {});

/// An adapter program's whole main: `TOOL [ALGO] [--list [--list-format F]] [--idle] [--force]
/// [--version] [--help]`, then serve() on stdin/stdout; errors are printed once as "TOOL: error: ..." with
/// their exit code (errors/report.hpp).
int adapter_main(std::string_view tool, int argc, char** argv);

} // namespace slamfuse::run
