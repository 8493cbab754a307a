#pragma once
// The stream's poses (t, q as x y z w) as Eigen isometries and back: header-only, Eigen alone, so that an
// adapter built out of tree against the adapter package converts as slamfuse does (lib/geometry uses it).
#include "stream/records.hpp"

#include <Eigen/Geometry>

namespace slamfuse::stream {

inline Eigen::Isometry3d to_isometry(const Pose& pose) {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() =
        Eigen::Quaterniond(pose.q[3], pose.q[0], pose.q[1], pose.q[2]).normalized().toRotationMatrix();
    T.translation() = Eigen::Vector3d(pose.t[0], pose.t[1], pose.t[2]);
    return T;
}

inline Pose to_pose(const Eigen::Isometry3d& T) {
    Eigen::Quaterniond q(T.linear());
    q.normalize();
    const Eigen::Vector3d& t = T.translation();
    return {{t.x(), t.y(), t.z()}, {q.x(), q.y(), q.z(), q.w()}};
}

/// A pose of a sensor's motion (T_world_sensor, the world its first frame) as the body's:
/// T_world_body = T_body_sensor T_world_sensor T_body_sensor^-1 (the world: the body frame at the start).
inline Eigen::Isometry3d body_motion(const Eigen::Isometry3d& T_body_sensor,
                                     const Eigen::Isometry3d& T_world_sensor) {
    return T_body_sensor * T_world_sensor * T_body_sensor.inverse();
}

} // namespace slamfuse::stream
