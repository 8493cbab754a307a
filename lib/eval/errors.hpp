#pragma once
// Absolute and relative pose errors (evo's definitions).
#include "geometry/trajectory.hpp"

#include <string>
#include <utility>
#include <vector>

namespace slamfuse::eval {

/// One error value per pose (APE) or per pair (RPE).
struct PoseErrors {
    std::vector<double> trans;   // metres: |t(E)|
    std::vector<double> rot_deg; // degrees: angle of R(E)
    std::vector<double> full;    // |E - I|_F (evo's "full" APE), unitless
    void add(const geometry::Pose3& E);
};

/// APE: E_i = G_i^-1 P_i for aligned estimates P_i; |t(E_i)| = |t(G_i) - t(P_i)|.
PoseErrors absolute_errors(const std::vector<geometry::Pose3>& gt, const std::vector<geometry::Pose3>& est);

enum class DeltaUnit { Frames, Metres, Seconds, Degrees };
std::string to_string(DeltaUnit u);                        // "f", "m", "s", "deg"
DeltaUnit delta_unit_from_string(const std::string& name); // throws std::invalid_argument

struct RpeOptions {
    double delta = 1;
    DeltaUnit unit = DeltaUnit::Frames;
    bool all_pairs = false;
    double rel_tolerance = 0.1; // all pairs in m/s/deg: |achieved - delta| <= rel_tolerance * delta (evo)
};

using IndexPairs = std::vector<std::pair<std::size_t, std::size_t>>;

/// Pairs (i, j), i < j, of pose indices (evo's filters). Frames: (0, d), (d, 2d), ... or with all_pairs
/// every (i, i + d). Metres, seconds, degrees over the accumulated path length, time or rotation angle
/// a_k of `poses`: without all_pairs, the ids where the quantity accumulated since the last id reaches
/// delta, paired consecutively; with all_pairs, for each i the j > i whose a_j - a_i is nearest to delta
/// (binary search: O(n log n)), kept when within the tolerance.
IndexPairs rpe_pairs(const std::vector<geometry::Pose3>& poses, const std::vector<std::int64_t>& stamps_ns,
                     const RpeOptions& options);

/// RPE: E_ij = (G_i^-1 G_j)^-1 (P_i^-1 P_j).
PoseErrors relative_errors(const std::vector<geometry::Pose3>& gt, const std::vector<geometry::Pose3>& est,
                           const IndexPairs& pairs);

} // namespace slamfuse::eval
