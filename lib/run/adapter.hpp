#pragma once
// The adapter side of the protocol (docs/adapter-protocol.md): serves one algorithm written against
// algorithm::Algorithm over a pair of file descriptors. A wrapper around an external SLAM library needs only
// to register its algorithm and call serve() from main (tools/slam-adapter/main.cpp is the whole program).
#include <string>

namespace slamfuse::run {

/// Reads slam-run's stream from `in_fd` and answers on `out_fd` until the end record. `algorithm`: the
/// algorithm to serve; empty: the one slam-run asks for. Returns the exit code: 0, kUsage (2) when it
/// refused the request (unknown algorithm or parameter), kAlgorithmFailed (4) when the algorithm threw.
/// A request of another protocol version is answered with this side's version, then refused (exit 2).
int serve(int in_fd, int out_fd, const std::string& algorithm = {});

} // namespace slamfuse::run
