#pragma once
// Quality of the sensor data the algorithm saw. No OpenCV here: the image metrics are the module
// slamfuse-image-metrics.so (image_metrics.hpp), loaded on the first image.
#include "stream/records.hpp"

#include <cstddef>

namespace slamfuse::eval {

struct ImageMetrics {
    double brightness = 0; // mean intensity (colour: of the gray conversion), 0..255
    double contrast = 0;   // population standard deviation of the intensity
    double sharpness = 0;  // Tenengrad: sum over pixels of sqrt(Gx^2 + Gy^2) / (width x height), 3x3 Sobel
    double keypoints = 0;  // ORB keypoints found (OpenCV defaults, at most orb_features)
};

/// Metrics of an 8-bit image (mono, RGB or BGR). Throws std::invalid_argument on other formats.
ImageMetrics image_metrics(const stream::Image& image, int orb_features = 1000);

/// Share of depth pixels holding a measurement: non-zero (Depth16/Mono16) or finite and > 0 (Depth32F).
double depth_valid_ratio(const stream::Image& depth);

struct CloudMetrics {
    double points = 0;     // returns in the scan
    double mean_range = 0; // mean of sqrt(x^2 + y^2 + z^2) over finite points, metres
};
CloudMetrics cloud_metrics(const stream::PointCloud& cloud);

} // namespace slamfuse::eval
