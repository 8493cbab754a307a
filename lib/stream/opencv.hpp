#pragma once
// Zero-copy bridges between stream images and cv::Mat. Include only where OpenCV is used: its headers
// are slow to compile. Link the target with opencv_core.
#include "stream/records.hpp"

#include <opencv2/core.hpp>
#include <stdexcept>

namespace slamfuse::stream {

inline int cv_type(PixelFormat format) {
    switch (format) {
    case PixelFormat::Mono8:
        return CV_8UC1;
    case PixelFormat::Mono16:
    case PixelFormat::Depth16:
        return CV_16UC1;
    case PixelFormat::Rgb8:
    case PixelFormat::Bgr8:
        return CV_8UC3;
    case PixelFormat::Depth32F:
        return CV_32FC1;
    }
    throw std::invalid_argument("no OpenCV type for pixel format");
}

/// A read-only cv::Mat header over a raw image's pixels (no copy; valid while the record is). An encoded
/// image has no pixels to view: take them from stream::pixels() (stream/pixels.hpp) first.
inline const cv::Mat as_mat(const Image& image) {
    if (image.encoded())
        throw std::invalid_argument("an encoded (PNG/JPEG) image has no pixels to view: decode it with "
                                    "stream::pixels()");
    return cv::Mat(static_cast<int>(image.height), static_cast<int>(image.width), cv_type(image.format),
                   const_cast<std::uint8_t*>(image.data), image.stride);
}

/// An Image over a cv::Mat's pixels (no copy; valid while the Mat is), ready for encode().
inline Image as_image(const cv::Mat& mat, PixelFormat format, double depth_scale = 0) {
    if (mat.type() != cv_type(format))
        throw std::invalid_argument("cv::Mat type does not match the pixel format");
    return {static_cast<std::uint32_t>(mat.cols),
            static_cast<std::uint32_t>(mat.rows),
            static_cast<std::uint32_t>(mat.step[0]),
            format,
            depth_scale,
            mat.data};
}

} // namespace slamfuse::stream
