#include "eval/projection.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace slamfuse::eval {

std::string to_string(Plane p) {
    switch (p) {
    case Plane::XY:
        return "xy";
    case Plane::XZ:
        return "xz";
    case Plane::YZ:
        return "yz";
    }
    return "?";
}

Plane plane_from_string(const std::string& s) {
    for (auto p : {Plane::XY, Plane::XZ, Plane::YZ})
        if (to_string(p) == s) return p;
    throw std::invalid_argument("unknown plane '" + s + "' (xy, xz, yz)");
}

Eigen::Vector3d euler_sxyz(const Eigen::Matrix3d& R) {
    const double cy = std::sqrt(R(0, 0) * R(0, 0) + R(1, 0) * R(1, 0));
    const double pitch = std::atan2(-R(2, 0), cy);
    if (!(cy > 4 * std::numeric_limits<double>::epsilon()))
        return {std::atan2(-R(1, 2), R(1, 1)), pitch, 0.0};
    return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

geometry::Pose3 project(const geometry::Pose3& pose, Plane plane) {
    const int normal = plane == Plane::XY ? 2 : plane == Plane::XZ ? 1 : 0;
    const double angle = euler_sxyz(pose.linear())(normal);
    geometry::Pose3 out = geometry::Pose3::Identity();
    out.linear() = Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(normal)).toRotationMatrix();
    out.translation() = pose.translation();
    out.translation()(normal) = 0;
    return out;
}

void project(std::vector<geometry::Pose3>& poses, Plane plane) {
    for (auto& P : poses)
        P = project(P, plane);
}

} // namespace slamfuse::eval
