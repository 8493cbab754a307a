#pragma once
// Which topics of a bag a conversion reads: the flags', else the dataset's presets (presets.cpp), else
// (for the generic `rosbag`) the bag's only topic of each kind.
#include "datasets/common/convert.hpp"
#include "datasets/readers/rosbag/rosbag.hpp"

#include <string>

namespace slamfuse::bag {
class Bag;
}

namespace slamfuse::datasets {

/// The chosen topics; empty: none of that kind. `pose` may be `/tf@CHILD`.
struct ChosenTopics {
    std::string lidar, image, imu, pose;
};

/// Throws DatasetError for a flag's topic that the bag lacks or that is of another kind, and when neither
/// a LiDAR nor an image topic results; several candidates of one kind for `rosbag` are a warning. No pose
/// topic is chosen when the options name a ground-truth file.
ChosenTopics choose_topics(const bag::Bag& bag, const RosbagOptions& options, ConvertReport& report);

} // namespace slamfuse::datasets
