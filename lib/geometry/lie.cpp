#include "geometry/lie.hpp"

#include <cmath>

namespace slamfuse::geometry {

Eigen::Isometry3d se3_exp(const Vector6d& twist) {
    const Eigen::Vector3d v = twist.head<3>(), w = twist.tail<3>();
    const double t = w.norm();
    const Eigen::Matrix3d W = skew(w), W2 = W * W;
    double a, b; // (1 - cos t)/t^2, (t - sin t)/t^3
    if (t < 1e-6) {
        a = 0.5 - t * t / 24;
        b = 1.0 / 6 - t * t / 120;
    } else {
        a = (1 - std::cos(t)) / (t * t);
        b = (t - std::sin(t)) / (t * t * t);
    }
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = t < 1e-12 ? Eigen::Matrix3d(Eigen::Matrix3d::Identity() + W)
                           : Eigen::AngleAxisd(t, w / t).toRotationMatrix();
    T.translation() = (Eigen::Matrix3d::Identity() + a * W + b * W2) * v;
    return T;
}

Vector6d se3_log(const Eigen::Isometry3d& pose) {
    const Eigen::AngleAxisd aa(pose.linear());
    const double t = aa.angle();
    const Eigen::Vector3d w = aa.axis() * t;
    const Eigen::Matrix3d W = skew(w), W2 = W * W;
    // V^-1 = I - W/2 + (1/t^2) (1 - (t sin t) / (2 (1 - cos t))) W^2
    const double c = t < 1e-6 ? 1.0 / 12 : (1 - t * std::sin(t) / (2 * (1 - std::cos(t)))) / (t * t);
    Vector6d twist;
    twist.head<3>() = (Eigen::Matrix3d::Identity() - 0.5 * W + c * W2) * pose.translation();
    twist.tail<3>() = w;
    return twist;
}

} // namespace slamfuse::geometry
