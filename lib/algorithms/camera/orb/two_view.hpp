#pragma once
// Monocular geometry: the first two views from an essential matrix, and new points triangulated between
// two keyframes.
#include "algorithms/camera/orb/config.hpp"
#include "algorithms/camera/orb/frame.hpp"
#include "algorithms/camera/orb/map.hpp"

#include <optional>

namespace slamfuse::algorithms::orb {

/// Linear (DLT) triangulation of pixels pa, pb seen from T_acw, T_bcw; kept when in front of both
/// cameras, reprojecting within `max_px` in both, and seen under a parallax of at least `min_parallax_rad`.
std::optional<Eigen::Vector3d> triangulate(const Eigen::Isometry3d& T_aw, const Eigen::Isometry3d& T_bw,
                                           const Eigen::Vector2d& pa, const Eigen::Vector2d& pb,
                                           const Pinhole& camera, double max_px, double min_parallax_rad);

struct TwoView {
    Eigen::Isometry3d T_ba;                 // second camera from the first; |t| = 1
    std::vector<std::pair<int, int>> pairs; // keypoint in a, keypoint in b
    std::vector<Eigen::Vector3d> points;    // in a's frame, one a pair
};
enum class TwoViewStatus { Ok, FewMatches, LowParallax };

/// Matches a and b (brute force, ratio test), E by RANSAC (OpenCV, 1 px, the five-point solver), the pose
/// that puts most points in front (recoverPose), then triangulates the inliers. Ok when at least
/// init_matches/2 points survive and their median parallax reaches init_parallax_deg.
TwoViewStatus two_view(const Frame& a, const Frame& b, const Pinhole& camera, const OrbConfig& config,
                       TwoView& out);

/// The median parallax two views need to initialise, by the direction of the baseline (the second camera's
/// centre in the first camera's frame): init_forward_parallax_deg within kForwardConeDeg of the optical axis,
/// else init_parallax_deg. A baseline across the image can be confused with a rotation (the bas-relief
/// ambiguity: the mirrored motion, docs/orb-vs-orb-slam2.md) unless the parallax is large; a forward or
/// backward one has no rotational twin, and its parallax grows slowly (none at the focus of expansion).
inline constexpr double kForwardConeDeg = 30;
double needed_parallax_deg(const Eigen::Vector3d& baseline, const OrbConfig& config);

/// New map points from keypoints of keyframe `newer` without a point matched (brute force, ratio test)
/// to keypoints of `older` without one. Returns how many were made.
int triangulate_new(Map& map, int newer, int older, const Pinhole& camera, const OrbConfig& config,
                    const std::vector<double>& sigma);

} // namespace slamfuse::algorithms::orb
