#pragma once
// The camera as orb sees it: a pinhole model after undistortion (and rectification for a stereo pair),
// with the maps that produce such images from the raw ones.
#include "algorithms/camera/undistortion.hpp"
#include "stream/records.hpp"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace slamfuse::algorithms::orb {

struct Pinhole {
    double fx = 0, fy = 0, cx = 0, cy = 0;
    int width = 0, height = 0;
    cv::Matx33d K() const { return {fx, 0, cx, 0, fy, cy, 0, 0, 1}; }
    /// Pixel of a point in the camera frame (z > 0).
    Eigen::Vector2d project(const Eigen::Vector3d& p) const {
        return {fx * p.x() / p.z() + cx, fy * p.y() / p.z() + cy};
    }
    /// Point at depth z seen at pixel (u, v).
    Eigen::Vector3d back_project(double u, double v, double z) const {
        return {(u - cx) / fx * z, (v - cy) / fy * z, z};
    }
};

/// A monocular or RGB-D camera: its pinhole model after undistortion, and T_body_camera.
struct MonoRig {
    Pinhole camera;
    camera::Undistortion undistort;
    Eigen::Isometry3d T_body_camera = Eigen::Isometry3d::Identity();
};

/// A rectified stereo pair: both images share `camera` (the rectified left), the right one is `baseline`
/// metres along x; T_body_camera is the rectified left camera in the body frame.
struct StereoRig {
    Pinhole camera;
    double baseline = 0;
    camera::Undistortion left, right;
    Eigen::Isometry3d T_body_camera = Eigen::Isometry3d::Identity();
};

/// Checks a camera description (pinhole, positive intrinsics and size, a usable distortion);
/// throws std::invalid_argument naming what is unusable.
void check_camera(const stream::SensorInfo& info);
MonoRig make_mono_rig(const stream::SensorInfo& camera);
/// Rectification (OpenCV's Bouguet, zero disparity at infinity) from both cameras' intrinsics,
/// distortion (none or radtan) and T_body_sensor.
StereoRig make_stereo_rig(const stream::SensorInfo& left, const stream::SensorInfo& right);

} // namespace slamfuse::algorithms::orb
