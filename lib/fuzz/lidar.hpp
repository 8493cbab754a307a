#pragma once
// LiDAR perturbations on a scan's points (sensor frame, metres).
#include "fuzz/values.hpp"
#include "stream/records.hpp"

#include <cstdint>
#include <vector>

namespace slamfuse::fuzz {

/// Applies LiDAR perturbation `kind` to `points` in place (points may be removed or added).
void perturb_lidar(const std::string& kind, const Values& values, std::vector<stream::Point>& points,
                   std::uint64_t seed);

} // namespace slamfuse::fuzz
