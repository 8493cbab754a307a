#pragma once
// KISS-ICP's adaptive correspondence threshold. After each scan the correction the registration applied to
// the constant-velocity prediction, dT = T_pred^-1 T_est, gives the model deviation
//   delta = 2 r_max sin(theta / 2) + |t|   (theta, t: rotation angle and translation of dT;
//                                           the rotation term bounds how far a point at r_max moved),
// kept only for scans that moved more than min_motion. sigma = sqrt(mean(delta^2)) (initial_sigma before any
// sample); the registration takes correspondences within 3 sigma and a Geman-McClure scale of sigma / 3.
#include <Eigen/Geometry>

namespace slamfuse::algorithms::kiss {

class AdaptiveThreshold {
  public:
    AdaptiveThreshold(double max_range, double initial_sigma, double min_motion)
        : max_range_(max_range), initial_sigma_(initial_sigma), min_motion_(min_motion) {}

    void add(const Eigen::Isometry3d& correction, const Eigen::Isometry3d& motion);
    double sigma() const;
    void reset() { sum_squares_ = 0, count_ = 0; }

  private:
    double max_range_, initial_sigma_, min_motion_;
    double sum_squares_ = 0;
    long count_ = 0;
};

} // namespace slamfuse::algorithms::kiss
