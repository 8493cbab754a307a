#pragma once
// KITTI odometry segment errors, as the devkit's evaluate_odometry.cpp computes them.
#include "geometry/trajectory.hpp"

#include <vector>

namespace slamfuse::eval {

struct KittiOptions {
    std::size_t step = 10;                                               // a segment starts every 10 frames
    std::vector<double> lengths{100, 200, 300, 400, 500, 600, 700, 800}; // metres of ground-truth path
    double frame_period_s = 0.1;                                         // the devkit's speed: 10 Hz frames
};

/// One segment of calcSequenceErrors: t_err, r_err per metre (r_err in radians), speed in m/s.
struct KittiSegment {
    std::size_t first_frame = 0;
    double length = 0, t_err = 0, r_err = 0, speed = 0;
};

struct KittiLength {
    double length = 0;
    std::size_t segments = 0;
    double t_err_pct = 0, r_err_deg_per_100m = 0; // NaN when there is no segment of this length
};

/// saveErrorPlots' speed bins: the segments with |speed - bin| < 2 m/s (the windows overlap, so a
/// segment counts in two bins), bins 2, 4, ..., 24 m/s; values NaN below 3 segments (the devkit writes
/// a bin only with at least 3).
struct KittiSpeed {
    double speed_mps = 0;
    std::size_t segments = 0;
    double t_err_pct = 0, r_err_deg_per_100m = 0;
};

struct KittiResult {
    std::size_t segments = 0;
    double t_err_pct = 0, r_err_deg_per_100m = 0; // averages over all segments (NaN if none)
    std::vector<KittiLength> per_length;
    std::vector<KittiSpeed> per_speed;
};

/// For each first frame f = 0, step, 2 step, ... and each length L: the last frame l is the first with
/// d_l > d_f + L on the ground-truth path (binary search; the devkit scans linearly);
/// E = (P_f^-1 P_l)^-1 (G_f^-1 G_l); t_err = |t(E)| / L, r_err = angle(R(E)) / L;
/// speed = L / (frame_period (l - f + 1)) (the devkit counts both end frames).
std::vector<KittiSegment> kitti_segments(const std::vector<geometry::Pose3>& gt,
                                         const std::vector<geometry::Pose3>& est,
                                         const KittiOptions& options = {});

/// Mean t_err x 100 (%) and mean r_err in degrees x 100 (deg/100 m) over the segments, per length and per
/// speed bin. Over several sequences pass all their segments: the devkit's summary (saveStats on
/// total_err) averages over every segment of every sequence, not the sequences' means.
KittiResult kitti_summary(const std::vector<KittiSegment>& segments, const KittiOptions& options = {});

/// kitti_summary(kitti_segments(gt, est)).
KittiResult kitti_segment_errors(const std::vector<geometry::Pose3>& gt,
                                 const std::vector<geometry::Pose3>& est, const KittiOptions& options = {});

} // namespace slamfuse::eval
