#include "eval/input_metrics.hpp"

#include "eval/image_metrics.hpp"
#include "modules/modules.hpp"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace slamfuse::eval {

ImageMetrics image_metrics(const stream::Image& image, int orb_features) {
    if (image.format != stream::PixelFormat::Mono8 && image.format != stream::PixelFormat::Rgb8 &&
        image.format != stream::PixelFormat::Bgr8)
        throw std::invalid_argument("image metrics need an 8-bit image, got " +
                                    stream::to_string(image.format));
    return modules::get<ImageMetricsModule>("image-metrics").image_metrics(image, orb_features);
}

double depth_valid_ratio(const stream::Image& depth) {
    const double pixels = static_cast<double>(depth.width) * depth.height;
    if (pixels == 0) return 0;
    const bool integer =
        depth.format == stream::PixelFormat::Depth16 || depth.format == stream::PixelFormat::Mono16;
    if (!integer && depth.format != stream::PixelFormat::Depth32F)
        throw std::invalid_argument("depth metrics need a 16-bit or float depth image, got " +
                                    stream::to_string(depth.format));
    std::size_t valid = 0;
    for (std::uint32_t r = 0; r < depth.height; ++r) {
        const std::uint8_t* row = depth.data + std::size_t{r} * depth.stride;
        for (std::uint32_t c = 0; c < depth.width; ++c) {
            if (integer) {
                std::uint16_t v;
                std::memcpy(&v, row + 2 * c, 2);
                valid += v != 0;
            } else {
                float v;
                std::memcpy(&v, row + 4 * c, 4);
                valid += std::isfinite(v) && v > 0;
            }
        }
    }
    return static_cast<double>(valid) / pixels;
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
