#pragma once
// Small pictures of sensor data for the report. No OpenCV here: images are encoded by the module
// slamfuse-thumbnails.so (thumbnail_image.hpp).
#include "diagnose/run_data.hpp"
#include "stream/records.hpp"

namespace slamfuse::diagnose {

/// An 8-bit image (mono, RGB, BGR) or a depth image (scaled to its own 1st..99th percentile range),
/// resized with area averaging to at most `max_width` pixels wide, as JPEG (quality 90).
std::vector<unsigned char> encode_thumbnail(const stream::Image& image, int max_width);

/// Every k-th point's x, y so that at most `max_points` remain (k = ceil(n / max_points)); non-finite
/// points are dropped.
std::vector<float> top_view_points(const stream::PointCloud& cloud, std::size_t max_points);

} // namespace slamfuse::diagnose
