#pragma once
// The analysis of slam-diagnose: frames of interest, windows around them, what the input metrics did
// there, correlations of the error with each metric, and the command lines to replay each window.
#include "diagnose/correlation.hpp"
#include "diagnose/run_data.hpp"

#include <optional>

namespace slamfuse::diagnose {

struct Config {
    std::optional<double> ape;    // m: a frame whose APE exceeds this is of interest
    std::optional<double> rpe;    // m: ... whose RPE exceeds this
    std::optional<double> time_s; // s: ... whose compute time exceeds this
    std::optional<double> jump;   // m: ... whose estimate moved more than this since the last frame
    std::size_t window = 10;      // frames either side of a frame of interest
    // Sudden rises (RPE and estimate steps): value > m + k max(s, rel_floor m, abs_floor), where m and
    // s = 1.4826 MAD are the median and scaled median absolute deviation of the previous
    // `spike_baseline` finite values (at least `spike_min_history` of them).
    std::size_t spike_baseline = 30;
    std::size_t spike_min_history = 5;
    double spike_k = 6;
    double spike_rel_floor = 0.5;
    double spike_abs_floor = 1e-3; // m
    int max_lag = 3;               // correlations at lags -max_lag..max_lag frames
    // The error input metrics are ranked against: "lost" (1 for a frame the algorithm gave no pose for
    // once it had started, 0 for a posed one), "rpe" (local, per frame: what one bad input frame
    // spoils), "ape" (accumulated drift), or "auto" (the first of lost, rpe, ape the run has).
    std::string error = "auto";
    // The change of each metric at a failure's onset (onset.cpp): the `onset_before` frames just before
    // against the first `onset_after` frames of the failure, in units of the spread before (at least
    // `onset_spread_floor` x the metric's spread over the whole run); a frame "moved" when it lies more
    // than `onset_threshold` such spreads from the mean of the `onset_before` frames before it.
    std::size_t onset_before = 10;
    std::size_t onset_after = 3;
    double onset_threshold = 3;
    double onset_spread_floor = 0.1;
};

struct Reason {
    std::string kind; // "ape", "rpe", "time", "jump", "rpe-spike", "jump-spike", "event"
    double value = kNaN;
    double limit = kNaN; // the threshold, or the spike's baseline median
    std::string detail;  // event kind and message
    double score = 0;    // value / threshold; spike: rise / (k * spread); events: fixed (see docs)
};

struct FrameOfInterest {
    std::uint64_t frame = 0;
    std::int64_t stamp_ns = 0;
    std::vector<Reason> reasons;
    double score = 0; // the largest of its reasons
};

/// Spike scores of a series in index order (0 where none; NaN values are skipped), as in Config.
std::vector<double> spike_scores(const std::vector<double>& values, const Config& config,
                                 std::vector<double>* baselines = nullptr);

/// Frames meeting any criterion, ranked by score (highest first, then by frame).
std::vector<FrameOfInterest> frames_of_interest(const RunData& run, const Config& config);

struct MetricChange {
    std::string metric;
    double baseline_mean = kNaN, baseline_std = kNaN; // over frames outside every window
    double before_mean = kNaN;                        // the `window` frames before the window
    double during_mean = kNaN;                        // the window's frames
    double change = kNaN;                             // during_mean - baseline_mean
    double relative = kNaN;                           // change / |baseline_mean|
    double z = kNaN;                                  // change / baseline_std
    double before_z = kNaN;                           // (before_mean - baseline_mean) / baseline_std
    // At the failure's onset (Config::onset_*): the frames just before against the first of the failure.
    double onset_before_mean = kNaN, onset_after_mean = kNaN;
    double onset_spread = kNaN;        // max(std before, floor x std over the run)
    double onset_z = kNaN;             // (onset_after_mean - onset_before_mean) / onset_spread
    std::optional<std::int64_t> moved; // the first frame that moved, relative to the onset
    bool suspect_target = false;       // the quantity a prime-suspect perturbation acts on
};

/// A perturbation that began at or just before a failure's onset: the prime suspect.
struct Suspect {
    std::string kind;        // "brightness"
    std::string description; // as the stream recorded it: "brightness(delta=-250)"
    std::uint64_t first = 0; // the first frame of its run of perturbed frames
};

/// One ranked cause of a failure: a suspect perturbation, or an input metric that moved.
struct Cause {
    std::string kind; // "perturbation" or "metric"
    std::string name; // the perturbation's description, or the metric
    std::uint64_t frame = 0;
    double onset_z = kNaN; // metrics: MetricChange::onset_z
    std::string text;      // "brightness(delta=-250) began at frame 60", "brightness fell (onset z -33.2)"
};

struct Window {
    std::uint64_t first = 0, last = 0; // frame ids, inclusive
    std::int64_t first_stamp_ns = 0, last_stamp_ns = 0;
    std::vector<FrameOfInterest> frames; // ranked
    double score = 0;
    std::optional<std::uint64_t> peak_frame; // largest APE (else RPE) in the window
    double peak_error = kNaN;
    std::vector<EventData> events;
    std::vector<std::string> perturbations;             // distinct descriptions applied in the window
    std::vector<MetricChange> changes;                  // ranked as causes (rank_causes), else by |z|
    std::uint64_t onset = 0;                            // the window's earliest frame of interest
    std::optional<std::uint64_t> lost_first, lost_last; // the run of lost frames from the onset
    std::vector<Suspect> suspects; // perturbations begun at/just before the onset, latest first
    std::vector<Cause> causes;     // suspects, then the metrics that moved, in order
    std::string headline;          // "frames 60-89 lost: brightness(delta=-250) began at frame 60"
    std::string replay;            // slam-run ... --from-frame F --max-frames K
    std::string pipeline;          // the recorded upstream stages | replay
};

/// The runs of lost frames (series "lost" = 1) as [first, last] frame ids, in frame order.
std::vector<std::pair<std::uint64_t, std::uint64_t>> lost_runs(const RunData& run);

/// Windows [f - N, e + N] around each frame of interest f, where e is the last frame of the run of lost
/// frames that holds f (f itself when f is not lost: a failure's window spans it until tracking is
/// back), clamped to the run and merged when they overlap or touch; ranked by their best frame's score.
std::vector<Window> make_windows(const RunData& run, const std::vector<FrameOfInterest>& frames,
                                 const Config& config);

/// Each metric's change at the onset of `window` (its earliest frame of interest) and the frame it moved
/// first (Config::onset_*), written into window.changes; the suspects, the lost run and the headline.
void onset_changes(const RunData& run, Window& window, const Config& config);

/// Orders window.changes: the metrics that moved before those that did not, earlier before later, then a
/// suspect's own indicator and the quantity it acts on, then |onset z|, then |z|; fills window.causes.
void rank_causes(Window& window);

/// The input metric a perturbation kind acts on directly ("brightness" -> "brightness", "blur" ->
/// "sharpness", "contrast" -> "contrast"); "" when none.
std::string metric_acted_on(const std::string& perturbation_kind);

/// Per metric: the window's frames and the `lead` frames before it against the frames outside every
/// window (the whole run when fewer than 3 frames lie outside).
std::vector<MetricChange> metric_changes(const RunData& run, const std::vector<Window>& windows,
                                         const Window& window, std::size_t lead);

/// The replay command and the full pipeline for frames [first, last], from the stream's provenance
/// (slam-run's own arguments without any --from-frame/--max-frames), else "slam-run ALGO ...".
void restart_commands(const RunData& run, Window& window);

struct MetricCorrelation {
    std::string error; // "ape" or "rpe"
    std::string metric;
    std::vector<LaggedCorrelation> lags;
    LaggedCorrelation best; // largest |spearman| (then |pearson|, then smallest |lag|)
};

struct Diagnosis {
    std::vector<FrameOfInterest> frames;
    std::vector<Window> windows;
    std::vector<MetricCorrelation> correlations;   // for every error x metric
    std::string primary_error;                     // "ape" when present, else "rpe", else ""
    std::vector<std::string> ranked_inputs;        // input metrics by |best spearman| with the primary error
    std::vector<std::string> ranked_perturbations; // perturbed_<kind> indicators, the same way
    std::string headline;                          // the top window's headline ("" without windows)
    std::string correlation_headline; // "most correlated with lost over the run: depth_valid_ratio"
};

/// Error values of the run's frames in order ("ape", "rpe", "compute_ms") or a metric (NaN where absent).
/// A per-frame series in frame order: "ape", "rpe", "compute_ms", "lost" (see Config::error), or an input.
std::vector<double> series(const RunData& run, const std::string& name);

Diagnosis diagnose(const RunData& run, const Config& config);

} // namespace slamfuse::diagnose
