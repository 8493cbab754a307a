#pragma once
// Descriptor matching: map points against a frame by projection (with a pose prior), or any two descriptor
// sets by brute force with a ratio test (without one).
#include "algorithms/camera/orb/camera.hpp"
#include "algorithms/camera/orb/frame.hpp"
#include "algorithms/camera/orb/map.hpp"
#include "algorithms/camera/orb/vocabulary.hpp"

#include <utility>
#include <vector>

namespace slamfuse::algorithms::orb {

struct Match {
    int point;    // map point, or the index into the train set
    int keypoint; // keypoint of the frame
};

/// Each of `points` projected with T_cw; the frame's keypoint within `radius` pixels (times its level's
/// scale) with the smallest Hamming distance below `max_distance`, unless the second best is within 10%
/// of it; each keypoint keeps its best point.
std::vector<Match> match_by_projection(const Map& map, const std::vector<int>& points, const Frame& frame,
                                       const Pinhole& camera, const Eigen::Isometry3d& T_cw, double radius,
                                       int max_distance, const std::vector<double>& sigma);

/// Brute force: for each row of `query`, the nearest row of `train` if below max_distance and below
/// ratio times the second nearest; each train row used once (its nearest query wins).
std::vector<Match> match_brute_force(const cv::Mat& query, const cv::Mat& train, int max_distance,
                                     double ratio);

/// As match_brute_force, but a query row is compared only with the train rows under the same vocabulary
/// node (`query_nodes`, `train_nodes`: the direct indexes) for which `usable` is set (ORB-SLAM's
/// SearchByBoW); a row alone in its node needs only max_distance. Matches are (train row, query row).
/// ORB-SLAM's rotation consistency check of (train row, query row) matches: the differences of their
/// keypoints' angles in a histogram of 30 bins of 12 degrees; the matches of the three fullest bins are
/// kept (of those, a bin under a tenth of the fullest is not): a rigid motion turns every true match alike.
std::vector<Match> consistent_rotation(const std::vector<Match>& matches,
                                       const std::vector<cv::KeyPoint>& train,
                                       const std::vector<cv::KeyPoint>& query);

std::vector<Match> match_by_nodes(const cv::Mat& query, const FeatureVector& query_nodes,
                                  const cv::Mat& train, const FeatureVector& train_nodes,
                                  const std::vector<char>& usable, int max_distance, double ratio);

} // namespace slamfuse::algorithms::orb
