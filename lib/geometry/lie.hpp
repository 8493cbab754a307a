#pragma once
// SE(3) exponential and logarithm (used by the LiDAR odometry methods): twists are (v, w), translation first.
//   exp([v, w]) = (R, V v) with R = exp([w]x) (Rodrigues) and V = I + (1 - cos t)/t^2 [w]x + (t - sin t)/t^3
//   [w]x^2, t = |w|; log inverts it (V^-1 in closed form). Small angles fall back to the series.
// Accuracy: rotations to a few ulps; translations too, except for 1e-6 <= t < ~1e-2, where the closed forms
// cancel (1 - cos t): relative errors up to about eps / t for exp and eps / t^2 for log (7e-5 at t = 1e-6).
#include <Eigen/Geometry>

namespace slamfuse::geometry {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// exp of the twist (v, w): rotation exp([w]x), translation V v.
Eigen::Isometry3d se3_exp(const Vector6d& twist);
/// The twist (v, w) with exp(v, w) = pose and |w| in [0, pi].
Vector6d se3_log(const Eigen::Isometry3d& pose);

/// [v]x, the cross-product matrix: skew(v) u = v x u.
inline Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
    Eigen::Matrix3d m;
    m << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
    return m;
}

} // namespace slamfuse::geometry
