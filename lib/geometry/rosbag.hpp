#pragma once
// Poses from one topic of a ROS 1 bag (format 2.0), for `slam-eval --est bag:FILE:TOPIC`.
#include "geometry/trajectory.hpp"

#include <string>

namespace slamfuse::geometry {

/// Reads geometry_msgs/PoseStamped, geometry_msgs/PoseWithCovarianceStamped or nav_msgs/Odometry
/// messages of `topic`; stamps from the message headers (exact nanoseconds). Uncompressed chunks only:
/// a compressed (bz2, lz4) chunk, a missing topic or another message type is a TrajectoryError.
/// Messages are sorted by stamp; a repeated stamp keeps the first message.
Trajectory read_bag_trajectory(const std::string& path, const std::string& topic);

/// "bag:FILE:TOPIC" split at the last ':'; false when `spec` does not start with "bag:".
bool parse_bag_spec(const std::string& spec, std::string& file, std::string& topic);

} // namespace slamfuse::geometry
