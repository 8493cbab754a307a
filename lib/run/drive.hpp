#pragma once
// slam-run's loop: forward every input record, hand the algorithm the data records of the sensor kinds
// it consumes, and append its estimate sensor, poses, events and per-frame timings. A failing algorithm
// leaves an event; the rest of the input is still forwarded and the output stream is complete.
#include "run/runner.hpp"
#include "stream/reader.hpp"
#include "stream/stage.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <string>

namespace slamfuse::run {

struct DriveConfig {
    bool restart_on_failure = false; // start a fresh instance at the next frame after a failure
    std::uint64_t from_frame = 0;    // frames before this one are forwarded, not processed
    std::uint64_t max_frames = std::numeric_limits<std::uint64_t>::max(); // frames given to the algorithm
    std::map<std::string, std::string> params; // recorded in the estimate sensor's description
    /// Told of every input record once it is forwarded and offered (slam-run's progress line); outside
    /// the timed region.
    std::function<void(const stream::Record&)> on_record;
};

struct DriveSummary {
    std::uint64_t frames = 0;      // frames the algorithm processed
    std::uint64_t poses = 0;       // online poses
    std::uint64_t final_poses = 0; // kPoseFinal poses
    std::uint64_t failures = 0;    // crashes, timeouts, errors
    std::uint64_t restarts = 0;
    std::string first_failure; // "frame 12: adapter killed by signal 11 (SIGSEGV) ..."
    std::string start_failure; // "did not start: adapter 'false' exited with status 1 before its handshake"
    int start_code = 0;        // then the exit code it calls for (errors.hpp: 5, 4 or 2)
};

/// Runs `make()`'s algorithm over the whole input. When `make()` throws (the algorithm did not start),
/// the input is still forwarded, with an event saying why at the end and the end record, and the summary
/// says so. Throws input faults (StreamError) after forwarding every good record.
DriveSummary drive(stream::Reader& input, stream::StageOutput& output, const RunnerFactory& make,
                   const DriveConfig& config);

} // namespace slamfuse::run
