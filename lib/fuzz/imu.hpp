#pragma once
// IMU perturbations on one batch of samples (rad/s, m/s^2).
#include "fuzz/values.hpp"
#include "stream/records.hpp"

#include <cstdint>
#include <vector>

namespace slamfuse::fuzz {

/// Applies IMU perturbation `kind` to `samples` in place (samples may be removed).
void perturb_imu(const std::string& kind, const Values& values, std::vector<stream::ImuSample>& samples,
                 std::uint64_t seed);

} // namespace slamfuse::fuzz
