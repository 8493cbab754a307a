#include "algorithms/orb/camera.hpp"

#include "geometry/se3.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace slamfuse::orb {

namespace {

cv::Mat distortion_of(const stream::SensorInfo& info) {
    cv::Mat d = cv::Mat::zeros(1, 5, CV_64F);
    if (info.distortion_model == "radtan")
        for (std::size_t i = 0; i < info.distortion.size() && i < 5; ++i)
            d.at<double>(0, static_cast<int>(i)) = info.distortion[i];
    return d;
}

bool distorted(const stream::SensorInfo& info) {
    if (info.distortion_model != "radtan") return false;
    for (double k : info.distortion)
        if (k != 0) return true;
    return false;
}

Pinhole pinhole_of(const stream::SensorInfo& info) {
    return {info.intrinsics[0], info.intrinsics[1],           info.intrinsics[2],
            info.intrinsics[3], static_cast<int>(info.width), static_cast<int>(info.height)};
}

} // namespace

cv::Mat Undistorter::apply(const cv::Mat& image, int interpolation) const {
    if (map1.empty()) return image;
    cv::Mat out;
    cv::remap(image, out, map1, map2, interpolation, cv::BORDER_CONSTANT, cv::Scalar(0));
    return out;
}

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
    const std::string& d = info.distortion_model;
    if (!d.empty() && d != "none" && d != "radtan")
        throw std::invalid_argument(who + "distortion model '" + d + "' is not supported (none, radtan)");
    for (double v : info.distortion)
        if (!std::isfinite(v)) throw std::invalid_argument(who + "distortion is not finite");
}

MonoRig make_mono_rig(const stream::SensorInfo& info) {
    check_camera(info);
    MonoRig rig;
    rig.camera = pinhole_of(info);
    rig.T_body_camera = geometry::from_stream(info.T_body_sensor);
    if (distorted(info)) {
        const cv::Mat K(rig.camera.K());
        cv::initUndistortRectifyMap(K, distortion_of(info), cv::Mat(), K,
                                    cv::Size(rig.camera.width, rig.camera.height), CV_16SC2,
                                    rig.undistort.map1, rig.undistort.map2);
    }
    return rig;
}

StereoRig make_stereo_rig(const stream::SensorInfo& left, const stream::SensorInfo& right) {
    check_camera(left);
    check_camera(right);
    if (left.width != right.width || left.height != right.height)
        throw std::invalid_argument("stereo pair: the two cameras differ in size");
    const Eigen::Isometry3d T_body_left = geometry::from_stream(left.T_body_sensor);
    // X_right = R X_left + t.
    const Eigen::Isometry3d T_right_left = geometry::from_stream(right.T_body_sensor).inverse() * T_body_left;
    if (T_right_left.translation().norm() < 1e-3)
        throw std::invalid_argument("stereo pair: the cameras have no baseline in their T_body_sensor");
    cv::Matx33d R;
    cv::Vec3d t;
    for (int i = 0; i < 3; ++i) {
        t[i] = T_right_left.translation()[i];
        for (int j = 0; j < 3; ++j)
            R(i, j) = T_right_left.linear()(i, j);
    }
    const cv::Size size(static_cast<int>(left.width), static_cast<int>(left.height));
    const cv::Mat K1(pinhole_of(left).K()), K2(pinhole_of(right).K());
    const cv::Mat D1 = distortion_of(left), D2 = distortion_of(right);
    cv::Mat R1, R2, P1, P2, Q;
    cv::stereoRectify(K1, D1, K2, D2, size, R, t, R1, R2, P1, P2, Q, cv::CALIB_ZERO_DISPARITY, 0);
    StereoRig rig;
    rig.camera = {P1.at<double>(0, 0), P1.at<double>(1, 1), P1.at<double>(0, 2),
                  P1.at<double>(1, 2), size.width,          size.height};
    rig.baseline = -P2.at<double>(0, 3) / P2.at<double>(0, 0);
    if (!(rig.baseline > 0) || !std::isfinite(rig.baseline))
        throw std::invalid_argument("stereo pair: the right camera is not to the right of the left one");
    cv::initUndistortRectifyMap(K1, D1, R1, P1, size, CV_16SC2, rig.left.map1, rig.left.map2);
    cv::initUndistortRectifyMap(K2, D2, R2, P2, size, CV_16SC2, rig.right.map1, rig.right.map2);
    // X_rect = R1 X_left, so T_left_rect rotates by R1^T.
    Eigen::Matrix3d R1e;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
            R1e(i, j) = R1.at<double>(i, j);
    Eigen::Isometry3d T_left_rect = Eigen::Isometry3d::Identity();
    T_left_rect.linear() = R1e.transpose();
    rig.T_body_camera = T_body_left * T_left_rect;
    return rig;
}

} // namespace slamfuse::orb
