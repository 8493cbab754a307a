#pragma once
// Poses between Eigen and OpenCV: a 4x4 CV_64F matrix [R t; 0 1] (OpenCV's odometry Rt), its float Matx
// (OpenCV's kinfu volume and raycast poses), and a rotation vector with a translation (rvec, the Rodrigues
// vector of R, and tvec, 3x1 CV_64F each, as solvePnP takes them).
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

namespace slamfuse::algorithms::camera {

/// The pose of a 4x4 CV_64F Rt (its bottom row taken as [0 0 0 1]), and back.
Eigen::Isometry3d from_cv(const cv::Mat& Rt);
cv::Mat to_cv(const Eigen::Isometry3d& T);
cv::Matx44f to_cv_float(const Eigen::Isometry3d& T);

struct RvecTvec {
    cv::Mat rvec, tvec;
};
Eigen::Isometry3d from_rvec_tvec(const cv::Mat& rvec, const cv::Mat& tvec);
RvecTvec to_rvec_tvec(const Eigen::Isometry3d& T);

} // namespace slamfuse::algorithms::camera
