#pragma once
// loam's features (Zhang & Singh, RSS 2014, section V-A): along each ring, in azimuth order, the smoothness
// of point i over the set S of its 5 neighbours on each side,
//   c_i = | sum_{j in S} (p_j - p_i) | / (|S| |p_i|),
// large on edges (corners, poles), near 0 on planes; the sum is taken across the chord p_{i+5} - p_{i-5}
// (uneven spacing along a straight line, from dropped points, is no curvature; even spacing leaves the sum
// across it anyway). Unreliable points are never chosen: the 5 points on the far side of a depth jump
// between neighbours (occluded, their edge moves with the viewpoint), and points whose two neighbours are
// both farther than `parallel_ratio` |p_i| from them (surfaces nearly parallel to the beam). Each ring is cut
// into `sectors` of equal point count; in each, the largest c above `edge_threshold` become edge points (at
// most `edges_per_sector`), then the smallest c below `plane_threshold` become planar points (at most
// `planes_per_sector`); a chosen point's 5 neighbours on each side are not chosen after it (unless a gap of
// more than `suppress_gap` m separates them), which spreads the features over the sector. `flat` (LOAM's
// "less flat" set) holds every reliable point below `plane_threshold` that is not an edge: the dense planar
// points the map keeps.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace slamfuse::algorithms::loam {

struct FeatureConfig {
    int sectors = 6;
    int edges_per_sector = 20;
    int planes_per_sector = 50;
    double edge_threshold = 0.05;   // c above it: an edge candidate
    double plane_threshold = 0.002; // c below it: a planar candidate
    double occlusion_jump = 0.1;    // a depth step of more than this fraction of the nearer range
    double parallel_ratio = 0.015;  // both neighbours farther than this fraction of the range
    double suppress_gap = 0.2;      // metres; suppression stops at a gap wider than this
};

constexpr int kNeighbours = 5; // on each side of a point, for c and for suppression

/// c of every point of one ordered ring (`line` indexes `points`); NaN for the first and last 5.
std::vector<double> curvatures(const std::vector<Eigen::Vector3d>& points,
                               const std::vector<std::size_t>& line);

/// Which points of the ordered ring are unreliable (occluded or nearly parallel to the beam).
std::vector<bool> unreliable(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& line,
                             const FeatureConfig& config);

struct Features {
    std::vector<Eigen::Vector3d> edges, planes, flat;
};

/// Edge and planar points of a scan given its rings (ring_lines).
Features extract_features(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<std::vector<std::size_t>>& lines, const FeatureConfig& config);

} // namespace slamfuse::algorithms::loam
