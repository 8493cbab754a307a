#include "algorithms/camera/undistortion.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <stdexcept>

namespace slamfuse::algorithms::camera {

void check_distortion(const stream::SensorInfo& camera) {
    const std::string who = "camera '" + camera.name + "': ";
    const std::string& model = camera.distortion_model;
    if (!model.empty() && model != "none" && model != "radtan" && model != "equidistant")
        throw std::invalid_argument(who + "unknown distortion model '" + model +
                                    "' (none, radtan or equidistant)");
    for (double k : camera.distortion)
        if (!std::isfinite(k)) throw std::invalid_argument(who + "distortion is not finite");
    if (!distorted(camera)) return;
    const std::size_t n = camera.distortion.size();
    if (model == "radtan" && (n < 4 || n > 5))
        throw std::invalid_argument(who + "radtan distortion needs 4 or 5 coefficients, got " +
                                    std::to_string(n));
    if (model == "equidistant" && n != 4)
        throw std::invalid_argument(who + "equidistant distortion needs 4 coefficients, got " +
                                    std::to_string(n));
}

bool distorted(const stream::SensorInfo& camera) {
    if (camera.distortion_model != "radtan" && camera.distortion_model != "equidistant") return false;
    for (double k : camera.distortion)
        if (k != 0) return true;
    return false;
}

cv::Mat distortion_coefficients(const stream::SensorInfo& camera) {
    const bool equidistant = camera.distortion_model == "equidistant";
    cv::Mat d = cv::Mat::zeros(1, equidistant ? 4 : 5, CV_64F);
    if (distorted(camera))
        for (int i = 0; i < d.cols && i < static_cast<int>(camera.distortion.size()); ++i)
            d.at<double>(0, i) = camera.distortion[static_cast<std::size_t>(i)];
    return d;
}

cv::Mat camera_matrix(const stream::SensorInfo& camera) {
    const auto [fx, fy, cx, cy] = camera.intrinsics;
    return (cv::Mat_<double>(3, 3) << fx, 0, cx, 0, fy, cy, 0, 0, 1);
}

cv::Mat Undistortion::apply(const cv::Mat& image, int interpolation) const {
    if (map1.empty()) return image;
    cv::Mat out;
    cv::remap(image, out, map1, map2, interpolation, cv::BORDER_CONSTANT, cv::Scalar(0));
    return out;
}

Undistortion make_undistortion(const stream::SensorInfo& camera, int map_type, const cv::Mat& R,
                               const cv::Mat& P) {
    check_distortion(camera);
    Undistortion u;
    if (!distorted(camera) && R.empty()) return u;
    const cv::Mat K = camera_matrix(camera);
    const cv::Size size(static_cast<int>(camera.width), static_cast<int>(camera.height));
    if (camera.distortion_model == "equidistant")
        cv::fisheye::initUndistortRectifyMap(K, distortion_coefficients(camera),
                                             R.empty() ? cv::Mat::eye(3, 3, CV_64F) : R, P.empty() ? K : P,
                                             size, map_type, u.map1, u.map2);
    else
        cv::initUndistortRectifyMap(K, distortion_coefficients(camera), R, P.empty() ? K : P, size, map_type,
                                    u.map1, u.map2);
    return u;
}

} // namespace slamfuse::algorithms::camera
