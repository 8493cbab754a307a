#pragma once
// Projecting poses onto a coordinate plane before the metrics (evo's --project_to_plane).
#include "geometry/se3.hpp"

#include <string>
#include <vector>

namespace slamfuse::eval {

enum class Plane { XY, XZ, YZ };
std::string to_string(Plane p);                // "xy", "xz", "yz"
Plane plane_from_string(const std::string& s); // throws std::invalid_argument

/// Static-xyz Euler angles (a, b, c) of R = Rz(c) Ry(b) Rx(a), as transformations.euler_from_matrix(R,
/// 'sxyz') of evo and rpg_trajectory_evaluation (rpg's 'rzyx' is the same triple reversed: yaw c first):
///   a = atan2(R21, R22), b = atan2(-R20, sqrt(R00^2 + R10^2)), c = atan2(R10, R00);
///   when sqrt(R00^2 + R10^2) <= 4 eps (gimbal lock): a = atan2(-R12, R11), c = 0.
Eigen::Vector3d euler_sxyz(const Eigen::Matrix3d& R);

/// As evo's PosePath3D.project: with n the axis normal to the plane (z for xy, y for xz, x for yz), the
/// position's n coordinate becomes 0 and the rotation becomes the rotation about n by the angle of n in
/// the static-xyz Euler angles of R = Rz(c) Ry(b) Rx(a) (transformations.euler_from_matrix 'sxyz'):
///   a = atan2(R21, R22), b = atan2(-R20, sqrt(R00^2 + R10^2)), c = atan2(R10, R00);
///   when sqrt(R00^2 + R10^2) <= 4 eps (gimbal lock): a = atan2(-R12, R11), c = 0.
/// So xy keeps the yaw c, xz the pitch b, yz the roll a.
geometry::Pose3 project(const geometry::Pose3& pose, Plane plane);
void project(std::vector<geometry::Pose3>& poses, Plane plane);

} // namespace slamfuse::eval
