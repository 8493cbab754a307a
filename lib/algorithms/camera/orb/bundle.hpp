#pragma once
// Sliding-window bundle adjustment (Ceres): the poses of the last `window` keyframes and every point they
// see, against the reprojections in all keyframes that see those points (older keyframes held fixed).
//
// Residual of point X seen by keyframe (R, t) at (u, v), level scale s, with p = R X + t:
//   r = (fx p_x / p_z + cx - u, fy p_y / p_z + cy - v [, that u - bf / p_z - u_right]) / s
// the third term where the observation has a depth (stereo, or RGB-D with a virtual baseline: bf is
// fx times the baseline), under a Huber loss at the 95% chi-square bound (5.991 for 2, 7.815 for 3 terms).
// Afterwards, observations beyond that bound are dropped from the map.
#include "algorithms/camera/orb/camera.hpp"
#include "algorithms/camera/orb/map.hpp"

#include <vector>

namespace slamfuse::algorithms::orb {

struct BundleSettings {
    int window = 5;
    int iterations = 10;
    double bf = 0;     // fx * baseline, for the depth term
    int min_fixed = 1; // keyframes held fixed when none outside the window sees the points (2 for mono)
};

/// Returns the number of observations dropped as outliers.
int bundle_adjust(Map& map, const Pinhole& camera, const std::vector<double>& sigma,
                  const BundleSettings& settings);

} // namespace slamfuse::algorithms::orb
