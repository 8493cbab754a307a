#pragma once
// SE(3) exponential and logarithm for the LiDAR odometry methods: twists are (v, w), translation first.
//   exp([v, w]) = (R, V v) with R = exp([w]x) (Rodrigues) and V = I + (1 - cos t)/t^2 [w]x + (t - sin t)/t^3
//   [w]x^2, t = |w|; log inverts it (V^-1 in closed form). Small angles fall back to the series.
#include <Eigen/Geometry>

namespace slamfuse::algorithms::lidar {

using Vector6d = Eigen::Matrix<double, 6, 1>;

Eigen::Isometry3d se3_exp(const Vector6d& twist);
Vector6d se3_log(const Eigen::Isometry3d& pose);

inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

} // namespace slamfuse::algorithms::lidar
