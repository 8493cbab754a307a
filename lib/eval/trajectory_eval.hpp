#pragma once
// Everything slam-eval computes from a ground-truth and an estimated trajectory.
#include "eval/align.hpp"
#include "eval/associate.hpp"
#include "eval/errors.hpp"
#include "eval/kitti.hpp"
#include "eval/projection.hpp"
#include "eval/stats.hpp"
#include "eval/subtrajectory.hpp"
#include "eval/time_window.hpp"

#include <optional>

namespace slamfuse::eval {

struct TrajectoryConfig {
    TimeWindow window; // on the ground truth, before association
    AssociateOptions associate;
    std::int64_t t_offset_ns = 0; // added to the estimate's stamps for the association (evo --t_offset)
    AlignOptions align;
    std::optional<Plane> plane; // projection after the alignment, before every metric (as evo)
    RpeOptions rpe;
    bool kitti = false;
    std::optional<SubtrajectoryOptions> subtrajectory; // rpg's relative errors
};

struct TrajectoryResult {
    Association association = Association::Nearest; // the one used (Index when there were no stamps)
    Alignment alignment_method = Alignment::Se3;
    geometry::Sim3 alignment;
    double alignment_spread = 0;       // alignment_spread(): NaN when the method estimates no rotation
    bool alignment_degenerate = false; // alignment_spread < kDegenerateSpread: rotation about the path
                                       // axis undetermined (APE rotation meaningless), with a warning
    Matched matched;                   // est poses already aligned
    PoseErrors ape;                    // one per pair
    IndexPairs rpe_pairs;              // indices into matched
    PoseErrors rpe;                    // one per RPE pair
    Statistics ape_trans, ape_rot, ape_full, rpe_trans, rpe_rot;
    std::optional<KittiResult> kitti;
    std::vector<KittiSegment> kitti_segments; // for the devkit's average over several sequences
    std::optional<SubtrajectoryResult> subtrajectory;
    std::vector<std::string> warnings;
};

/// Cuts the ground truth to the time window, associates, aligns, projects, and computes APE, RPE (pairs
/// chosen on the aligned estimates, as evo) and, when asked, KITTI segment errors (on the associated
/// pairs) and rpg's sub-trajectory errors (on the associated pairs as estimated, with the alignment's
/// scale, not projected). Throws std::runtime_error when nothing pairs
/// up or there are too few pairs for the alignment or for RPE.
TrajectoryResult evaluate_trajectory(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                                     const TrajectoryConfig& config);

} // namespace slamfuse::eval
