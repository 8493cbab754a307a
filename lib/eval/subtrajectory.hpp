#pragma once
// rpg_trajectory_evaluation's relative errors over sub-trajectories of given lengths.
#include "eval/stats.hpp"
#include "geometry/se3.hpp"

#include <string>
#include <vector>

namespace slamfuse::eval {

struct SubtrajectoryOptions {
    /// Sub-trajectory lengths as fractions of the ground-truth path length (rpg's percentages, default
    /// 10 %..50 %), each truncated to centimetres as rpg's Trajectory.truncate(pct * length, 2) ...
    std::vector<double> fractions{0.1, 0.2, 0.3, 0.4, 0.5};
    /// ... or, when not empty, lengths in metres (rpg's RelDistances, which win over the percentages).
    std::vector<double> lengths_m;
    double max_diff_ratio = 0.2; // rpg: max_dist_diff = 0.2 x length
};

/// "10%,20%,50%" (fractions of the ground-truth path) or "5,10,20" (metres); not both kinds. Throws
/// std::invalid_argument on anything else (an empty item, a value <= 0, a fraction above 100 %).
SubtrajectoryOptions parse_subtrajectory_lengths(const std::string& list);

struct SubtrajectoryLength {
    double length = 0; // metres
    std::size_t pairs = 0;
    Statistics trans, trans_pct, rot_deg, yaw_deg, gravity_deg, rot_deg_per_m;
    std::vector<double> trans_values; // trans of every pair, in start order (for box plots)
};

struct SubtrajectoryResult {
    double path_length = 0; // of the ground truth the fractions refer to
    double scale = 1;       // applied to the estimate's relative translations (the alignment's scale)
    std::vector<SubtrajectoryLength> lengths;
};

/// rpg's compute_relative_error on the associated pairs, the estimate as estimated (rpg passes the
/// unaligned p_es, q_es and the alignment's scale). d = cumulative path of `gt`; for each start i the end
/// j >= i whose d_j - d_i is nearest to the length L, kept when |d_j - d_i - L| < 0.2 L (the first of equal
/// distances); fewer than 2 such pairs: none (rpg: "Too few samples"). Per pair, with full inverses:
///   dE = E_i^-1 E_j (translation x scale), dG = G_i^-1 G_j, X = dG^-1 dE, and X in the world axes of the
///   estimate's end pose, W = [Rj 0; 0 1] X [Rj^T 0; 0 1] (Rj the rotation of E_j);
///   trans = |t(W)|, trans_pct = trans / L x 100, rot_deg = angle(W), rot_deg_per_m = rot_deg / L,
///   yaw_deg = |c|, gravity_deg = sqrt(a^2 + b^2) with (a, b, c) = euler_sxyz(R(W)) in degrees.
/// `gt_path_length` is the length of the whole ground truth (rpg: of its raw ground truth in the
/// evaluated time range), for the fractions.
SubtrajectoryResult subtrajectory_errors(const std::vector<geometry::Pose3>& gt,
                                         const std::vector<geometry::Pose3>& est, double gt_path_length,
                                         double scale, const SubtrajectoryOptions& options);

} // namespace slamfuse::eval
