#pragma once
// What a slam-run output stream holds for a test: the estimated poses and the events, by frame.
#include "stream/records.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace slamfuse::test {

struct RunOutput {
    std::map<std::uint64_t, stream::Pose> poses; // estimates (of Estimate sensors) by frame
    std::map<std::uint64_t, std::vector<stream::EventKind>> events;
    std::map<std::uint64_t, std::vector<std::string>> messages; // each event's message, as in `events`
    bool complete = false;                                      // the stream ended with its end record
};

/// Reads a slam-run output file (throws on a missing or corrupt file).
RunOutput read_run_output(const std::string& path);

} // namespace slamfuse::test
