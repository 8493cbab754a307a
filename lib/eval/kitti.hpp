#pragma once
// KITTI odometry segment errors, as the devkit's evaluate_odometry.cpp computes them.
#include "geometry/trajectory.hpp"

#include <vector>

namespace slamfuse::eval {

struct KittiOptions {
    std::size_t step = 10;                                               // a segment starts every 10 frames
    std::vector<double> lengths{100, 200, 300, 400, 500, 600, 700, 800}; // metres of ground-truth path
};

struct KittiLength {
    double length = 0;
    std::size_t segments = 0;
    double t_err_pct = 0, r_err_deg_per_100m = 0; // NaN when there is no segment of this length
};

struct KittiResult {
    std::size_t segments = 0;
    double t_err_pct = 0, r_err_deg_per_100m = 0; // averages over all segments (NaN if none)
    std::vector<KittiLength> per_length;
};

/// For each first frame f = 0, step, 2 step, ... and each length L: the last frame l is the first with
/// d_l > d_f + L on the ground-truth path (binary search; the devkit scans linearly);
/// E = (P_f^-1 P_l)^-1 (G_f^-1 G_l); t_err = |t(E)| / L, r_err = angle(R(E)) / L.
/// Reported: mean t_err x 100 (%), mean r_err in degrees x 100 (deg/100 m).
KittiResult kitti_segment_errors(const std::vector<geometry::Pose3>& gt,
                                 const std::vector<geometry::Pose3>& est, const KittiOptions& options = {});

} // namespace slamfuse::eval
