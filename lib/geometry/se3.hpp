#pragma once
// SE(3) and Sim(3) helpers on Eigen. Poses are T_world_body as Eigen::Isometry3d (rotation and translation).
#include "stream/records.hpp"

#include <Eigen/Geometry>

namespace slamfuse::geometry {

using Pose3 = Eigen::Isometry3d;

/// Pose from a translation and a unit quaternion (w, x, y, z as Eigen stores them).
Pose3 make_pose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q);
/// The stream's (t, q xyzw) and back.
Pose3 from_stream(const stream::Pose& pose);
stream::Pose to_stream(const Pose3& pose);

/// Rotation angle in radians: acos(clamp((tr R - 1) / 2, -1, 1)), as the KITTI devkit and evo compute it
/// (on a slightly non-orthonormal matrix read from a file, other formulas give slightly other values).
double rotation_angle(const Eigen::Matrix3d& R);
inline double rotation_angle(const Pose3& T) {
    return rotation_angle(T.linear());
}

/// Similarity transform x -> s R x + t.
struct Sim3 {
    double scale = 1;
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();
};

/// Applies S to a pose: position s R p + t, orientation R R_p (as evo applies an alignment).
Pose3 apply(const Sim3& S, const Pose3& pose);

} // namespace slamfuse::geometry
