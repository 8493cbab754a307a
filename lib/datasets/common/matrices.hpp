#pragma once
// Rigid transforms from the row-major matrices of calibration files (KITTI, EuRoC T_BS, Kalibr T_cam_imu).
#include <Eigen/Geometry>

namespace slamfuse::datasets {

/// A row-major 3x3 rotation `r` (re-orthonormalised) and a translation `t`.
Eigen::Isometry3d rigid_from_rows(const double* r, const Eigen::Vector3d& t = Eigen::Vector3d::Zero());

/// A 3x4 row-major [R | t] (also the top of a 4x4) to an isometry; R is re-orthonormalised.
Eigen::Isometry3d from_rows_3x4(const double* m);

} // namespace slamfuse::datasets
