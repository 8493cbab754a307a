#include "algorithms/camera/orb/camera.hpp"

#include "geometry/se3.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <stdexcept>

namespace slamfuse::algorithms::orb {

namespace {

Pinhole pinhole_of(const stream::SensorInfo& info) {
    return {info.intrinsics[0], info.intrinsics[1],           info.intrinsics[2],
            info.intrinsics[3], static_cast<int>(info.width), static_cast<int>(info.height)};
}

} // namespace

void check_camera(const stream::SensorInfo& info) {
    const std::string who = "camera '" + info.name + "': ";
    if (info.camera_model != "pinhole")
        throw std::invalid_argument(who + "camera model '" + info.camera_model +
                                    "' is not supported (pinhole only)");
    if (info.width < 16 || info.height < 16) throw std::invalid_argument(who + "no usable image size");
    const auto& k = info.intrinsics;
    for (double v : k)
        if (!std::isfinite(v)) throw std::invalid_argument(who + "intrinsics are not finite");
    if (!(k[0] > 0) || !(k[1] > 0)) throw std::invalid_argument(who + "focal lengths must be positive");
    if (k[2] < 0 || k[2] > info.width || k[3] < 0 || k[3] > info.height)
        throw std::invalid_argument(who + "principal point outside the image");
    camera::check_distortion(info);
}

MonoRig make_mono_rig(const stream::SensorInfo& info) {
    check_camera(info);
    MonoRig rig;
    rig.camera = pinhole_of(info);
    rig.T_body_camera = geometry::from_stream(info.T_body_sensor);
    rig.undistort = camera::make_undistortion(info, CV_16SC2);
    return rig;
}

StereoRig make_stereo_rig(const stream::SensorInfo& left, const stream::SensorInfo& right) {
    check_camera(left);
    check_camera(right);
    if (left.width != right.width || left.height != right.height)
        throw std::invalid_argument("stereo pair: the two cameras differ in size");
    const auto fisheye = [](const stream::SensorInfo& s) {
        return s.distortion_model == "equidistant" && camera::distorted(s);
    };
    if (fisheye(left) || fisheye(right))
        throw std::invalid_argument("stereo pair: rectification of equidistant cameras is not supported");
    const Eigen::Isometry3d T_body_left = geometry::from_stream(left.T_body_sensor);
    // X_right = R X_left + t.
    const Eigen::Isometry3d T_right_left = geometry::from_stream(right.T_body_sensor).inverse() * T_body_left;
    if (T_right_left.translation().norm() < 1e-3)
        throw std::invalid_argument("stereo pair: the cameras have no baseline in their T_body_sensor");
    cv::Mat R, t;
    cv::eigen2cv(Eigen::Matrix3d(T_right_left.linear()), R);
    cv::eigen2cv(Eigen::Vector3d(T_right_left.translation()), t);
    const cv::Size size(static_cast<int>(left.width), static_cast<int>(left.height));
    const cv::Mat K1 = camera::camera_matrix(left), K2 = camera::camera_matrix(right);
    const cv::Mat D1 = camera::distortion_coefficients(left), D2 = camera::distortion_coefficients(right);
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(K1, D1, K2, D2, size, R, t, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
    StereoRig rig;
    rig.camera = {P1.at<double>(0, 0), P1.at<double>(1, 1), P1.at<double>(0, 2),
                  P1.at<double>(1, 2), size.width,          size.height};
    rig.baseline = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
    if (!(rig.baseline > 0) || !std::isfinite(rig.baseline))
        throw std::invalid_argument("stereo pair: the right camera is not to the right of the left one");
    rig.left = camera::make_undistortion(left, CV_16SC2, R1, P1);
    rig.right = camera::make_undistortion(right, CV_16SC2, R2, P2);
    // X_rect = R1 X_left, so T_left_rect rotates by R1^T.
    Eigen::Matrix3d R1e;
    cv::cv2eigen(R1, R1e);
    Eigen::Isometry3d T_left_rect = Eigen::Isometry3d::Identity();
    T_left_rect.linear() = R1e.transpose();
    rig.T_body_camera = T_body_left * T_left_rect;
    return rig;
}

} // namespace slamfuse::algorithms::orb
