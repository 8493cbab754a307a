#pragma once
// ROS 1 bags (lib/bag): `slam-convert rosbag`, and `newer-college` / `darpa-subt` (the same reader with
// that dataset's default topics). Frames: one per LiDAR scan (or per image when there is no LiDAR topic),
// the other data topic's nearest message within half a frame period joining it; with `sync_hz`, frames
// at t = t_start + k / sync_hz over the span every data topic covers, each data topic contributing its
// nearest message within half a period (a frame no topic reaches is left out) and the ground truth
// interpolated at t (linear, slerp). IMU samples keep their own rate, batched into the frames they
// precede. Stamps are the message headers'. Intrinsics from the camera's CameraInfo topic, extrinsics from
// /tf_static (calibration.hpp).
#include "datasets/common/convert.hpp"

#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Topic names; empty = the dataset's default (the first of its candidates the bag has), and for the
/// generic `rosbag` the bag's only topic of that type. A pose topic may be `/tf@CHILD` (lib/bag).
struct RosbagTopics {
    std::string lidar, image, imu, pose;
    std::string camera_info; // empty: beside the image topic (calibration.hpp)
};

struct RosbagOptions {
    std::string path;
    std::string dataset = "rosbag"; // rosbag, newer-college, darpa-subt
    RosbagTopics topics;
    std::string groundtruth; // a TUM/EuRoC trajectory file (Newer College's ground truth is not in its bags)
    double sync_hz = 0;      // 0: frames at the LiDAR's (or camera's) own messages
    std::string body_frame;  // T_body_sensor from /tf_static relative to it; empty: base_link, else the IMU's
};

/// Default topic candidates of a dataset, '|'-separated; empty for `rosbag`. Throws std::invalid_argument
/// for an unknown dataset name.
RosbagTopics default_topics(const std::string& dataset);

/// Throws UsageError for an option value no conversion takes (a negative `sync_hz`).
void check_options(const RosbagOptions& options);

/// A bag file, or a folder of the extracted layout (extracted.hpp); check_options first.
ConvertReport convert_rosbag(const RosbagOptions& options, ConvertContext& out);

} // namespace slamfuse::datasets
