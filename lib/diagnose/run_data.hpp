#pragma once
// What slam-diagnose reads from an enriched stream or a slam-eval per-frame CSV: one row per frame.
#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::diagnose {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One frame. Values that are not known stay NaN; `metrics` holds only the known input metrics.
struct FrameData {
    std::uint64_t frame = 0;
    std::int64_t stamp_ns = 0;
    double ape = kNaN;        // m, slam-eval's APE translation after alignment
    double rpe = kNaN;        // m, RPE translation of the pair ending here
    double compute_ms = kNaN; // slam-run's per-frame time (metric record, else its timing record)
    std::map<std::string, double> metrics; // input metrics (brightness, ...) and "perturbed_<kind>" 0/1
    std::string perturbation;              // "kind(param=value ...)", ";"-joined
    std::optional<std::array<double, 3>> est, gt;     // positions of the estimated and ground-truth pose
    std::optional<std::array<double, 4>> est_q, gt_q; // their orientations (x, y, z, w)
};

struct EventData {
    std::uint64_t frame = 0;
    std::int64_t stamp_ns = 0;
    std::string kind; // "tracking-lost", "crashed", ... (stream::to_string(EventKind))
    std::string message;
};

/// A small picture of one frame's sensor data: an encoded image file (JPEG) ready to write.
struct Thumbnail {
    std::string sensor;
    std::vector<unsigned char> jpeg;
};

/// A LiDAR scan reduced for a top view: x, y pairs in the sensor frame, at most a few thousand points.
struct ScanTopView {
    std::string sensor;
    std::vector<float> xy;
};

struct RunData {
    std::string source; // "stream" or "csv"
    std::string dataset, sequence;
    std::vector<FrameData> frames; // ascending frame id
    std::vector<EventData> events;
    std::map<std::uint64_t, Thumbnail> thumbnails; // by frame: the first camera's image
    std::map<std::uint64_t, ScanTopView> scans;    // by frame: the first LiDAR's scan
    std::vector<std::vector<std::string>> stages;  // provenance: each stage's tool and arguments
    std::string algorithm;                         // of the estimate sensor, when described
    std::uint64_t metric_records = 0, estimate_records = 0, ground_truth_records = 0, image_records = 0,
                  scan_records = 0;
    std::vector<std::string> warnings; // what is missing and which command adds it
    std::string fault;                 // a stream fault after the good records ("" when complete)
};

/// Names of every input metric any frame holds, sorted.
std::vector<std::string> metric_names(const RunData& run);

} // namespace slamfuse::diagnose
