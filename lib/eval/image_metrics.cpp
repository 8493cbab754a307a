// The module slamfuse-image-metrics.so: image metrics through OpenCV (image_metrics.hpp).
#include "eval/image_metrics.hpp"
#include "modules/modules.hpp"
#include "stream/opencv.hpp"

#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

namespace slamfuse::eval {

namespace {

ImageMetrics compute(const stream::Image& image, int orb_features) {
    const cv::Mat view = stream::as_mat(image);
    cv::Mat gray;
    if (image.format == stream::PixelFormat::Rgb8)
        cv::cvtColor(view, gray, cv::COLOR_RGB2GRAY);
    else if (image.format == stream::PixelFormat::Bgr8)
        cv::cvtColor(view, gray, cv::COLOR_BGR2GRAY);
    else
        gray = view;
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

const ImageMetricsModule kModule{compute};

} // namespace

} // namespace slamfuse::eval

SLAMFUSE_MODULE(slamfuse::eval::kModule)
