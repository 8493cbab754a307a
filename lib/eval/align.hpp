#pragma once
// Aligning an estimated trajectory to the ground truth before APE.
#include "geometry/se3.hpp"

#include <string>
#include <vector>

namespace slamfuse::eval {

enum class Alignment {
    None,   // as estimated
    Origin, // the first estimate moved onto the first ground-truth pose: S = G_0 E_0^-1
    Se3,    // Umeyama rotation and translation on positions
    Sim3,   // Umeyama rotation, translation and scale (monocular)
    Scale,  // only Umeyama's scale, applied about the origin (evo --correct_scale without -a)
    PosYaw, // rpg_trajectory_evaluation's posyaw: translation and a rotation about z (gravity), 4 DoF
};
std::string to_string(Alignment a);
Alignment alignment_from_string(const std::string& name); // throws std::invalid_argument

struct AlignOptions {
    Alignment method = Alignment::Se3;
    long first_n = -1; // use only the first N pairs to estimate the alignment (-1: all)
};

/// Umeyama (1991): the least-squares S minimising sum |dst_i - (s R src_i + t)|^2.
///   mu = means, Sigma = 1/n sum (dst_i - mu_d)(src_i - mu_s)^T = U D V^T,
///   W = diag(1, 1, det(U) det(V)), R = U W V^T, s = tr(D W) / sigma_s^2, t = mu_d - s R mu_s,
///   sigma_s^2 = 1/n sum |src_i - mu_s|^2. Positions are centred first, so large coordinates
///   (UTM, 5e6 m) lose no precision. Throws std::runtime_error on fewer than 3 points or a degenerate set.
geometry::Sim3 umeyama(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
                       bool with_scale);

/// How far a point set is from a straight line: s2 / s1, the second and first singular values of the
/// centred positions (square roots of the two largest eigenvalues of their covariance); 0 on a line.
double line_spread(const std::vector<Eigen::Vector3d>& points);

/// Below this spread (of the ground truth or of the estimate), Umeyama's rotation about the path's axis
/// is undetermined: the 45 m straight KITTI raw drive has 0.0034, the real TUM, EuRoC and KITTI 00
/// trajectories 0.18 or more.
inline constexpr double kDegenerateSpread = 0.01;

/// The smaller line_spread of the ground-truth and the estimated positions that the alignment uses
/// (its first_n pairs), for the methods that estimate a rotation (se3, sim3); NaN for the others.
double alignment_spread(const std::vector<geometry::Pose3>& gt, const std::vector<geometry::Pose3>& est,
                        const AlignOptions& options);

/// rpg's get_best_yaw: the theta maximising tr(Rz(theta) C), with A = C01 - C10, B = C00 + C11:
/// tr(Rz C) = B cos(theta) + A sin(theta) + C22, so theta = atan2(A, B) (rpg writes pi/2 - atan2(B, A),
/// the same angle). Throws std::runtime_error when A = B = 0 (no horizontal information).
double best_yaw(const Eigen::Matrix3d& C);

/// rpg's alignPositionYaw, gt ~ Rz(theta) est + t. With first_n = 1 (rpg's n_aligned = 1), from the
/// first poses: C = R_est0 R_gt0^T, t = p_gt0 - Rz p_est0. Otherwise Umeyama without scale and with the
/// rotation restricted to yaw over the first_n (or all) pairs: C = sum (e_i - mu_e)(g_i - mu_g)^T,
/// t = mu_g - Rz mu_e.
geometry::Sim3 posyaw_alignment(const std::vector<geometry::Pose3>& gt,
                                const std::vector<geometry::Pose3>& est, long first_n);

/// The transform to apply to the estimates (geometry::apply) for the chosen method.
geometry::Sim3 alignment(const std::vector<geometry::Pose3>& gt, const std::vector<geometry::Pose3>& est,
                         const AlignOptions& options);

} // namespace slamfuse::eval
