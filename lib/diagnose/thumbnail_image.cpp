// The module slamfuse-thumbnails.so: thumbnails through OpenCV (thumbnail_image.hpp).
#include "diagnose/thumbnail_image.hpp"
#include "modules/modules.hpp"
#include "stream/opencv.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace slamfuse::diagnose {

namespace {

cv::Mat to_displayable(const stream::Image& image) {
    const cv::Mat m = stream::as_mat(image);
    switch (image.format) {
    case stream::PixelFormat::Mono8:
    case stream::PixelFormat::Bgr8:
        return m;
    case stream::PixelFormat::Rgb8: {
        cv::Mat bgr;
        cv::cvtColor(m, bgr, cv::COLOR_RGB2BGR);
        return bgr;
    }
    default: { // depth: stretch the 1st..99th percentile of valid values to 0..255
        cv::Mat f;
        m.convertTo(f, CV_32F);
        std::vector<float> valid;
        for (int y = 0; y < f.rows; ++y)
            for (int x = 0; x < f.cols; ++x)
                if (const float v = f.at<float>(y, x); std::isfinite(v) && v > 0) valid.push_back(v);
        cv::Mat out(f.size(), CV_8U, cv::Scalar(0));
        if (valid.empty()) return out;
        std::sort(valid.begin(), valid.end());
        const float lo = valid[valid.size() / 100], hi = valid[valid.size() * 99 / 100];
        const float scale = hi > lo ? 254.0f / (hi - lo) : 0.0f;
        for (int y = 0; y < f.rows; ++y)
            for (int x = 0; x < f.cols; ++x)
                if (const float v = f.at<float>(y, x); std::isfinite(v) && v > 0)
                    out.at<std::uint8_t>(y, x) =
                        static_cast<std::uint8_t>(1 + std::clamp((v - lo) * scale, 0.0f, 254.0f));
        return out;
    }
    }
}

std::vector<unsigned char> encode(const stream::Image& image, int max_width) {
    cv::Mat m = to_displayable(image);
    if (m.cols > max_width) {
        const int h = std::max(1, static_cast<int>(std::lround(double(m.rows) * max_width / m.cols)));
        cv::Mat small;
        cv::resize(m, small, cv::Size(max_width, h), 0, 0, cv::INTER_AREA);
        m = small;
    }
    std::vector<unsigned char> jpeg;
    cv::imencode(".jpg", m, jpeg, {cv::IMWRITE_JPEG_QUALITY, 90});
    return jpeg;
}

const ThumbnailModule kModule{encode};

} // namespace

} // namespace slamfuse::diagnose

SLAMFUSE_MODULE(slamfuse::diagnose::kModule)
