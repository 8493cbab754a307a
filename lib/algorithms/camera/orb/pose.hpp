#pragma once
// Camera pose from 3D-2D matches: PnP in a RANSAC loop (OpenCV), refined by Levenberg-Marquardt on the
// inliers, then the inliers re-counted against the refined pose.
#include "algorithms/camera/orb/camera.hpp"

#include <optional>
#include <vector>

namespace slamfuse::algorithms::orb {

struct PoseEstimate {
    Eigen::Isometry3d T_cw;
    std::vector<char> inlier; // per match
    int inliers = 0;
};

/// `world[i]` seen at `pixel[i]` with level scale `sigma[i]` (the threshold grows with it). `prior`, a
/// predicted T_cw, is a second start of the refinement. Nothing when fewer than `min_inliers` agree.
std::optional<PoseEstimate> estimate_pose(const std::vector<Eigen::Vector3d>& world,
                                          const std::vector<Eigen::Vector2d>& pixel,
                                          const std::vector<double>& sigma, const Pinhole& camera,
                                          double threshold_px, int min_inliers,
                                          const std::optional<Eigen::Isometry3d>& prior = std::nullopt);

} // namespace slamfuse::algorithms::orb
