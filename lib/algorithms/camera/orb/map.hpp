#pragma once
// The map orb tracks against: 3D points with an ORB descriptor each, and keyframes that observe them.
#include <Eigen/Geometry>
#include <opencv2/core.hpp>
#include <vector>

namespace slamfuse::algorithms::orb {

struct MapPoint {
    Eigen::Vector3d position; // world frame (the first camera's)
    cv::Mat descriptor;       // 1x32, the latest keyframe's observation
    int observations = 0;
    bool bad = false;
};

struct Keyframe {
    Eigen::Isometry3d T_cw; // world to camera
    std::vector<cv::KeyPoint> keypoints;
    cv::Mat descriptors;
    std::vector<double> u_right; // < 0: no depth term
    std::vector<int> point;      // map point of each keypoint, or -1
    int tracked() const;         // keypoints with a (good) map point
};

struct Map {
    std::vector<MapPoint> points;
    std::vector<Keyframe> keyframes;
    /// Indices of the good points seen by the `n` keyframes up to `last` (default the newest), without
    /// repeats.
    std::vector<int> local_points(int n, int last = -1) const;
};

} // namespace slamfuse::algorithms::orb
