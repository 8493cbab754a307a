#pragma once
// The boundary to OpenCV for image metrics: the module slamfuse-image-metrics.so (image_metrics.cpp)
// computes them, loaded by image_metrics() (input_metrics.cpp) on the first image.
#include "eval/input_metrics.hpp"

namespace slamfuse::eval {

/// The table of module "image-metrics"; `image_metrics` takes Mono8, Rgb8 or Bgr8 only.
struct ImageMetricsModule {
    ImageMetrics (*image_metrics)(const stream::Image& image, int orb_features);
};

} // namespace slamfuse::eval
