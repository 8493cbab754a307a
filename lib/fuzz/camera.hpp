#pragma once
// Camera perturbations on 8-bit images (mono, RGB or BGR). OpenCV header: include only where needed.
#include "fuzz/values.hpp"

#include <cstdint>
#include <opencv2/core.hpp>

namespace slamfuse::fuzz {

/// Applies camera perturbation `kind` (see catalogue.cpp) to `src`, writing a new image of the same size
/// and type to `dst` (never the same buffer as `src`). Random draws come from `seed` only (row by row, or
/// for `slamfuse_noise` OpenCV's generator over the whole image), so the result does not depend on the
/// number of threads. `rgb` says colour channels are R, G, B.
void perturb_camera(const std::string& kind, const Values& values, const cv::Mat& src, cv::Mat& dst,
                    std::uint64_t seed, bool rgb = false);

} // namespace slamfuse::fuzz
