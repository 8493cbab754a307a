#include "algorithms/lidar/kiss/adaptive_threshold.hpp"

#include <algorithm>
#include <cmath>

namespace slamfuse::algorithms::kiss {

void AdaptiveThreshold::add(const Eigen::Isometry3d& correction, const Eigen::Isometry3d& motion) {
    if (motion.translation().norm() < min_motion_) return;
    const double cos_theta = std::clamp((correction.linear().trace() - 1) / 2, -1.0, 1.0);
    const double theta = std::acos(cos_theta);
    const double delta = 2 * max_range_ * std::sin(theta / 2) + correction.translation().norm();
    sum_squares_ += delta * delta;
    ++count_;
}

double AdaptiveThreshold::sigma() const {
    return count_ == 0 ? initial_sigma_ : std::sqrt(sum_squares_ / static_cast<double>(count_));
}

} // namespace slamfuse::algorithms::kiss
