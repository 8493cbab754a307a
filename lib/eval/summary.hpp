#pragma once
// What one slam-eval run found: trajectory metrics, per-frame rows, run metrics, failure.
#include "eval/trajectory_eval.hpp"

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::eval {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// One estimated frame. Values that do not apply stay NaN (empty in the CSV).
struct FrameRow {
    std::int64_t stamp_ns = 0;
    std::uint64_t frame = 0;
    double ape = kNaN;                    // APE translation (m) of this estimate after alignment
    double rpe = kNaN;                    // RPE translation (m) of the pair that ends at this estimate
    std::map<std::string, double> inputs; // input metrics of this frame's sensor data
    std::string perturbation; // what slam-fuzz applied to this frame, "kind(param=value ...)"; ";"-joined
    double compute_ms = kNaN;
};

struct MedianP95 {
    double median = kNaN, p95 = kNaN; // ms
};

struct TimingSummary {
    std::size_t frames = 0;
    double mean_ms = kNaN, median_ms = kNaN, p95_ms = kNaN, max_ms = kNaN;
    double fps = kNaN;     // frames / total_s
    double total_s = kNaN; // sum of per-frame compute times
    // Moving each frame to an external adapter and its answer back (NaN in process).
    MedianP95 transport;
    // CPU time of the algorithm's process per frame, all its threads (NaN when not recorded): unlike the
    // wall time it hardly grows when other work shares the cores.
    MedianP95 cpu;
};

struct FailureCriteria {
    std::optional<double> ape;        // m: APE translation of a frame above this
    std::optional<double> rpe;        // m: RPE translation of a frame above this
    std::optional<std::size_t> stuck; // this many consecutive estimates with an unchanged pose
    std::optional<double> time_s;     // compute time of a frame above this
    bool events = true;               // crashed, tracking-lost, timeout, error events count as failure
};

struct FailureResult {
    bool failed = false;
    std::string reason;
    std::optional<std::uint64_t> first_frame;
};

struct EventSeen {
    std::uint64_t frame = 0;
    std::int64_t stamp_ns = 0;
    std::string kind, message;
};

struct StreamSeen {
    std::uint64_t records = 0;
    std::map<std::string, std::uint64_t> by_type;
    std::vector<std::string> sensors; // "id name (kind)"
    bool complete = true;
    std::string dataset, sequence;          // of the stream's info
    std::vector<std::string> algorithms;    // of its estimate sensors
    std::vector<std::string> perturbations; // the distinct descriptions slam-fuzz recorded (at most 8)
};

/// A file a result was computed from, as the result records it.
struct InputFile {
    std::string role, path; // role: "gt", "est", "gt_times", "est_times", "stream"
    std::string sha256;
    std::uint64_t bytes = 0;
};

/// What produced a result, so that it can be compared and reproduced from the JSON alone.
struct Provenance {
    std::string tool, version;
    std::string associate_requested; // the --associate value, "auto" included
    std::vector<InputFile> inputs;
};

/// One --gt/--est pair of a file-mode run over several sequences.
struct SequenceSummary {
    std::string gt_source, est_source;
    TrajectoryResult trajectory;
};

struct Summary {
    std::string mode; // "file" or "stream"
    Provenance provenance;
    bool keep_errors = false; // to_json writes the per-pair error series
    std::string gt_source, est_source;
    std::optional<TrajectoryConfig> settings; // what the trajectory metrics were asked for
    std::optional<TrajectoryResult> trajectory;
    std::vector<SequenceSummary> sequences; // file mode with several pairs (then no `trajectory`)
    std::optional<KittiResult> kitti_all;   // --kitti over them: every segment of every sequence
    std::vector<FrameRow> frames;
    std::optional<TimingSummary> timing;
    std::optional<double> peak_rss_mb;
    std::map<std::string, Statistics> input_metrics;
    std::map<std::string, Statistics> perturbed_input_metrics; // over the frames with a perturbation record
    std::vector<EventSeen> events;
    FailureResult failure;
    std::optional<StreamSeen> stream;
    std::vector<std::string> warnings;
};

/// Per-frame rows of the estimates: APE of each associated estimate, RPE at the second pose of each pair.
std::vector<FrameRow> frame_rows(const TrajectoryResult& result, const geometry::Trajectory& est,
                                 const std::vector<std::uint64_t>& frame_ids = {});

TimingSummary timing_summary(const std::vector<double>& compute_ms);

/// Checks the criteria in frame order; the first frame that meets any is the failure. `est` (the
/// estimates in frame order, as estimated) is for --fail-stuck: a pose is unchanged when it moved less
/// than 1e-6 m and turned less than 1e-6 rad; the failing frame is the first of the stuck run. An event
/// whose message begins "did not start" (slam-run's, when the algorithm never ran) is the failure, with
/// that message as the reason and no frame, whatever the criteria.
FailureResult detect_failure(const std::vector<FrameRow>& rows, const std::vector<geometry::Pose3>& est,
                             const std::vector<EventSeen>& events, const FailureCriteria& criteria);

std::string to_json(const Summary& summary);
std::string to_table(const Summary& summary);
/// Header: time,frame,ape,rpe,<input metrics...>,perturbation,compute_ms. Throws std::runtime_error.
void write_frames_csv(const std::string& path, const std::vector<FrameRow>& rows);

} // namespace slamfuse::eval
