#pragma once
// loam's scan-to-map registration: Gauss-Newton on SE(3) over point-to-line residuals of the scan's edge
// points and point-to-plane residuals of its planar points (residuals.hpp). Each iteration transforms the
// features with the current pose, finds the `neighbours` nearest map points of each (all within a search
// distance: `coarse_distance` in the first iteration, halved each iteration down to `max_distance`, which
// widens the basin when the prediction is poor, e.g. the second scan, before any velocity), fits a line or a
// plane to them and keeps the fits that are line- or plane-like; the normal equations, summed in parallel
// (TBB), carry a Huber weight w = min(1, huber / |e|). Iterations end when |dx| < convergence or after
// max_iterations; correspondences are found again every iteration.
#include "algorithms/lidar/loam/feature_map.hpp"
#include "algorithms/lidar/loam/features.hpp"

#include <Eigen/Geometry>

namespace slamfuse::algorithms::loam {

struct RegistrationSettings {
    std::size_t neighbours = 5;
    double max_distance = 1.0;     // metres
    double coarse_distance = 3.0;  // metres, the first iteration's
    double line_ratio = 3.0;       // l2 > 3 l1: the edge neighbours lie on a line
    double plane_tolerance = 0.05; // metres; every planar neighbour this close to the fitted plane
    double huber = 0.1;            // metres
    int max_iterations = 15;
    double convergence = 1e-3;
};

struct RegistrationResult {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); // T_world_sensor
    std::size_t edge_matches = 0, plane_matches = 0;        // accepted in the last iteration
    int iterations = 0;
    bool converged = false;
};

/// Registers the scan's features (sensor frame) to the maps, starting from `initial`.
RegistrationResult register_features(const Features& features, const FeatureMap& edges,
                                     const FeatureMap& planes, const Eigen::Isometry3d& initial,
                                     const RegistrationSettings& settings);

} // namespace slamfuse::algorithms::loam
