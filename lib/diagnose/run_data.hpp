#pragma once
// What slam-diagnose reads from an enriched stream or a slam-eval per-frame CSV: one row per frame.
#include "eval/summary.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::diagnose {

using eval::kNaN;

/// One frame: slam-eval's per-frame row, whose `inputs` here also hold a "perturbed_<kind>" 0/1
/// indicator for every perturbation kind of the run, and the frame's poses. Unknown values stay NaN.
struct FrameData : eval::FrameRow {
    std::optional<std::array<double, 3>> est, gt;     // positions of the estimated and ground-truth pose
    std::optional<std::array<double, 4>> est_q, gt_q; // their orientations (x, y, z, w)
};

/// An event slam-run reported: kind is stream::to_string(EventKind) ("tracking-lost", "crashed", ...).
using EventData = eval::EventSeen;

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
    std::optional<double> peak_rss_mb; // the largest peak RSS slam-run's timings report
};

/// Names of every input metric any frame holds, sorted.
std::vector<std::string> metric_names(const RunData& run);

} // namespace slamfuse::diagnose
