#pragma once
// Reading a run: an enriched stream (slam-eval --emit-stream) or slam-eval's per-frame CSV.
#include "diagnose/run_data.hpp"

#include <string>

namespace slamfuse::stream {
class Reader;
struct Perturbation;
} // namespace slamfuse::stream

namespace slamfuse::diagnose {

struct LoadConfig {
    int thumbnail_width = 240;      // pixels
    std::size_t scan_points = 4000; // most points kept per LiDAR scan for its top view
};

/// Reads the stream to its end: metric records (ape, rpe, compute_ms, input metrics), estimated and
/// ground-truth poses (the final estimates when there are any, as slam-eval does), timings, events,
/// perturbations, provenance, a thumbnail of every image of the first camera and a reduced scan of the
/// first LiDAR. A stream fault is kept in `fault` with every good record before it used.
RunData load_stream(stream::Reader& reader, const LoadConfig& config);

/// slam-eval --per-frame: time,frame,ape,rpe,<input metrics...>,perturbation,compute_ms.
/// Throws std::runtime_error naming the file and line on a malformed file.
RunData load_csv(const std::string& path);

/// The kinds named in a ";"-joined description: "blur(k=3);noise(std=2)" -> {"blur", "noise"}.
std::vector<std::string> perturbation_kinds(const std::string& description);

/// Adds to run.warnings what is missing (metrics, error, ground truth, estimates, images) and which
/// command adds it.
void note_missing(RunData& run);

} // namespace slamfuse::diagnose
