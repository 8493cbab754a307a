#pragma once
// A trajectory from one pose topic of a ROS 1 bag, for `slam-eval --gt/--est bag:FILE:TOPIC[@CHILD]`.
#include "geometry/trajectory.hpp"

#include <string>

namespace slamfuse::bag {

/// "bag:FILE:TOPIC" or "bag:FILE:TOPIC@CHILD", split at the last ':' (then at the last '@' of the topic
/// part). Returns false when `spec` does not start with "bag:"; throws BagError when it does but is not
/// of that form.
struct BagSpec {
    std::string file, topic, child;
};
bool parse_bag_spec(const std::string& spec, BagSpec& out);

/// The poses of a pose topic (Bag::poses) as a trajectory, stamps from the message headers (exact ns),
/// sorted by stamp; a repeated stamp keeps the first pose. A TFMessage topic (/tf) gives the transforms
/// of one child frame: `child`, or the only child frame the topic has (else BagError listing them).
/// Throws BagError (no such topic, not a pose type, no messages). `child_frame`, when given, receives
/// the frame whose poses these are (frame_name of the child frame; empty for types without one, such as
/// PoseStamped).
geometry::Trajectory read_bag_trajectory(const BagSpec& spec, std::string* child_frame = nullptr);

} // namespace slamfuse::bag
