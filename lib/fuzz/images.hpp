#pragma once
// The boundary to OpenCV for perturbations of images and depth: the module
// slamfuse-image-perturbations.so (images.cpp over camera.cpp, depth.cpp, jpeg.cpp) applies them, loaded by
// the fuzzer on the first perturbed image, so that LiDAR/IMU fuzzing and pass-through never load OpenCV.
#include "fuzz/values.hpp"
#include "stream/records.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace slamfuse::fuzz {

/// One perturbation of a chain on one image or depth record.
struct ImageStep {
    const std::string* kind;
    const Values* values;
    std::uint64_t seed;
};

/// A sensor's result buffers, reused frame after frame (the module's; opaque here).
struct ImageBuffers;

/// The table of module "image-perturbations". Results are views into `buffers`, valid until its next use.
struct ImagePerturbationModule {
    ImageBuffers* (*make_buffers)();
    void (*free_buffers)(ImageBuffers* buffers);
    /// The camera steps in order on an 8-bit image (perturb_camera; `rgb`: channels R, G, B).
    stream::Image (*camera)(ImageBuffers& buffers, const stream::Image& image,
                            const std::vector<ImageStep>& steps, bool rgb);
    /// The depth steps on metres (raw / scale, rounded once to float; Depth32F as is), then back to the
    /// image's format with `scale` (perturb_depth).
    stream::Image (*depth)(ImageBuffers& buffers, const stream::Image& image, double scale,
                           const std::vector<ImageStep>& steps);
    /// OpenCV's thread count (cv::setNumThreads).
    void (*set_threads)(int threads);
};

/// The threads the image perturbations use (> 0; applied when the module loads).
void set_image_threads(int threads);

/// The module's table (loads it on first use).
const ImagePerturbationModule& image_perturbations();

/// Buffers of the module, freed by it.
std::shared_ptr<ImageBuffers> make_image_buffers();

} // namespace slamfuse::fuzz
