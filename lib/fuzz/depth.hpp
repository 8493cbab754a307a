#pragma once
// Depth perturbations on a CV_32F image of metres, 0 = no measurement. OpenCV header: include only where
// needed.
#include "fuzz/values.hpp"

#include <cstdint>
#include <opencv2/core.hpp>

namespace slamfuse::fuzz {

/// Applies depth perturbation `kind` to `metres` in place; random draws per row from `seed`.
void perturb_depth(const std::string& kind, const Values& values, cv::Mat& metres, std::uint64_t seed);

} // namespace slamfuse::fuzz
