#include "geometry/se3.hpp"

#include "stream/eigen_pose.hpp"

#include <cmath>

namespace slamfuse::geometry {

Pose3 make_pose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
    Pose3 T = Pose3::Identity();
    T.linear() = q.normalized().toRotationMatrix();
    T.translation() = t;
    return T;
}

Pose3 from_stream(const stream::Pose& pose) {
    return stream::to_isometry(pose);
}

stream::Pose to_stream(const Pose3& pose) {
    return stream::to_pose(pose);
}

double rotation_angle(const Eigen::Matrix3d& R) {
    // R - R^T = 2 sin(theta) [axis]x; tr R = 1 + 2 cos(theta).
    const Eigen::Vector3d vee(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
    return std::atan2(0.5 * vee.norm(), 0.5 * (R.trace() - 1.0));
}

Pose3 apply(const Sim3& S, const Pose3& pose) {
    Pose3 out = Pose3::Identity();
    out.linear() = S.rotation * pose.linear();
    out.translation() = S.scale * (S.rotation * pose.translation()) + S.translation;
    return out;
}

} // namespace slamfuse::geometry
