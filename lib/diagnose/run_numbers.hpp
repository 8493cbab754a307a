#pragma once
// The headline numbers of a run, as report.html and diagnosis.json open with them.
#include "diagnose/run_data.hpp"
#include "eval/kitti.hpp"

#include <optional>

namespace slamfuse::diagnose {

struct RunNumbers {
    std::size_t frames = 0;
    std::size_t ape_frames = 0, rpe_frames = 0;
    double ape_rmse_m = kNaN; // sqrt(mean ape^2) over the frames with an APE (slam-eval's alignment)
    double rpe_rmse_m = kNaN; // the same over the per-frame RPE (the pair of estimates ending at the frame)
    double path_m = kNaN;     // ground-truth path length over the frames with both poses
    std::optional<eval::KittiResult> kitti; // when the path is at least the shortest KITTI length (100 m)
    eval::TimingSummary timing;             // of the frames' compute times
    std::optional<double> peak_rss_mb;
    std::size_t lost_events = 0; // tracking-lost events
};

/// Everything from the run's per-frame values and poses; KITTI's segment errors from the frames that have
/// an estimated and a ground-truth pose with orientation (relative errors: no alignment needed).
RunNumbers run_numbers(const RunData& run);

} // namespace slamfuse::diagnose
