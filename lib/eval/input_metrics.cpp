#include "eval/input_metrics.hpp"

#include "stream/opencv.hpp"

#include <cmath>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace slamfuse::eval {

ImageMetrics image_metrics(const stream::Image& image, int orb_features) {
    const cv::Mat view = stream::as_mat(image);
    cv::Mat gray;
    switch (image.format) {
    case stream::PixelFormat::Mono8:
        gray = view;
        break;
    case stream::PixelFormat::Rgb8:
        cv::cvtColor(view, gray, cv::COLOR_RGB2GRAY);
        break;
    case stream::PixelFormat::Bgr8:
        cv::cvtColor(view, gray, cv::COLOR_BGR2GRAY);
        break;
    default:
        throw std::invalid_argument("image metrics need an 8-bit image, got " +
                                    stream::to_string(image.format));
    }
    ImageMetrics m;
    cv::Scalar mean, stddev;
    cv::meanStdDev(gray, mean, stddev);
    m.brightness = mean[0];
    m.contrast = stddev[0];
    cv::Mat gx, gy, magnitude;
    cv::Sobel(gray, gx, CV_64F, 1, 0, 3);
    cv::Sobel(gray, gy, CV_64F, 0, 1, 3);
    cv::magnitude(gx, gy, magnitude);
    m.sharpness = cv::sum(magnitude)[0] / (static_cast<double>(gray.cols) * gray.rows);
    std::vector<cv::KeyPoint> keypoints;
    cv::ORB::create(orb_features)->detect(gray, keypoints);
    m.keypoints = static_cast<double>(keypoints.size());
    return m;
}

double depth_valid_ratio(const stream::Image& depth) {
    const cv::Mat view = stream::as_mat(depth);
    const double pixels = static_cast<double>(view.rows) * view.cols;
    if (pixels == 0) return 0;
    if (view.type() == CV_16UC1) return cv::countNonZero(view) / pixels;
    if (view.type() == CV_32FC1) {
        std::size_t valid = 0;
        for (int r = 0; r < view.rows; ++r) {
            const float* row = view.ptr<float>(r);
            for (int c = 0; c < view.cols; ++c)
                valid += std::isfinite(row[c]) && row[c] > 0;
        }
        return static_cast<double>(valid) / pixels;
    }
    throw std::invalid_argument("depth metrics need a 16-bit or float depth image, got " +
                                stream::to_string(depth.format));
}

CloudMetrics cloud_metrics(const stream::PointCloud& cloud) {
    CloudMetrics m;
    m.points = static_cast<double>(cloud.points.size());
    double sum = 0;
    std::size_t finite = 0;
    for (const stream::Point& p : cloud.points) {
        const double r = std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
        if (std::isfinite(r)) sum += r, ++finite;
    }
    m.mean_range = finite ? sum / static_cast<double>(finite) : 0;
    return m;
}

} // namespace slamfuse::eval
