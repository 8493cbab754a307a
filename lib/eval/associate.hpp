#pragma once
// Pairing estimated poses with ground-truth poses by time (or by index when there is no time).
#include "geometry/trajectory.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slamfuse::eval {

enum class Association {
    Nearest,     // evo: each stamp of the shorter trajectory takes the nearest stamp of the longer, if
                 // |dt| <= max_dt (not one-to-one; ties go to the earlier stamp)
    Greedy,      // TUM associate.py: all candidates with |dt| < max_dt, taken by increasing |dt|, one-to-one
    Interpolate, // ground truth interpolated at each estimate stamp (linear position, slerp rotation),
                 // when both bracketing ground-truth stamps are within max_dt of it (or one equals it)
    Index,       // pose i with pose i (trajectories without stamps; both the same length)
    Frame,       // stream mode: each estimate with the ground truth of its own frame id (the one nearest in
                 // time when the frame has several): the converter already decided what belongs together
};
std::string to_string(Association a);
Association association_from_string(const std::string& name); // throws std::invalid_argument

struct AssociateOptions {
    Association method = Association::Nearest;
    double max_dt = 0.01; // seconds
};

/// Pairs in increasing time: gt.poses[k] belongs with est.poses[k]; est_index[k] is the estimate's
/// index in the input, stamp_ns[k] its stamp (empty for Index).
struct Matched {
    std::vector<geometry::Pose3> gt, est;
    std::vector<std::size_t> est_index;
    std::vector<std::int64_t> stamp_ns;
    std::size_t size() const { return est.size(); }
};

/// Each pair's time in seconds since the first pair (its index when the pairs have no stamps).
std::vector<double> pair_times(const Matched& m);

/// Throws std::runtime_error when a trajectory has no stamps but the other has (or lengths differ for
/// Index). Chooses Index automatically when neither has stamps. `est_offset_ns` is added to every
/// estimate stamp before pairing by time (evo's --t_offset: t_est + offset ~ t_gt); the pairs keep the
/// estimate's own stamps. Index ignores it.
Matched associate(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                  const AssociateOptions& options, std::int64_t est_offset_ns = 0);

/// For Association::Frame: the ground truth re-stamped at each estimate's stamp, taken from the estimate's
/// own frame (the frame's ground-truth pose nearest in time); exact-time pairing then matches them.
/// `unmatched` counts estimates whose frame has no ground truth.
geometry::Trajectory ground_truth_of_frames(const geometry::Trajectory& gt,
                                            const std::vector<std::uint64_t>& gt_frames,
                                            const geometry::Trajectory& est,
                                            const std::vector<std::uint64_t>& est_frames,
                                            std::size_t& unmatched);

/// Pose at `t` between a (at ta) and b (at tb): position lerp, rotation slerp.
geometry::Pose3 interpolate(const geometry::Pose3& a, const geometry::Pose3& b, double fraction);

} // namespace slamfuse::eval
