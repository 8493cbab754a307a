// slam-convert rosbag, newer-college, darpa-subt: ROS 1 bags (or the extracted layout), the datasets with
// their default topics.
#include "datasets/common/errors.hpp"
#include "datasets/readers/rosbag/rosbag.hpp"
#include "subcommands.hpp"

#include <memory>
#include <string>
#include <utility>

namespace slamfuse::convert_tool {
namespace {

Subcommand add_bag(CLI::App& app, const Invocation& invocation, const std::string& name,
                   const std::string& what) {
    const auto o = std::make_shared<datasets::RosbagOptions>();
    o->dataset = name;
    auto* cmd = app.add_subcommand(name, what);
    const datasets::RosbagTopics d = datasets::default_topics(name);
    const auto dflt = [](const std::string& v) { return v.empty() ? std::string("the only one") : v; };
    cmd->add_option("path", o->path, "FILE.bag, or a folder of the extracted layout (docs/datasets.md)")
        ->required();
    cmd->add_option("--lidar-topic", o->topics.lidar,
                    "sensor_msgs/PointCloud2 topic (default: " + dflt(d.lidar) + ")");
    cmd->add_option("--image-topic", o->topics.image,
                    "sensor_msgs/Image or CompressedImage topic (default: " + dflt(d.image) + ")");
    cmd->add_option("--imu-topic", o->topics.imu, "sensor_msgs/Imu topic (default: " + dflt(d.imu) + ")");
    cmd->add_option("--pose-topic", o->topics.pose,
                    "ground-truth pose topic, /tf@CHILD for a tf frame (default: " +
                        (name == "rosbag" ? dflt(d.pose) : std::string("none")) + ")");
    cmd->add_option(
        "--camera-info-topic", o->topics.camera_info,
        "sensor_msgs/CameraInfo topic of the camera (default: camera_info beside the image topic)");
    cmd->add_option(
        "--body-frame", o->body_frame,
        "frame the extrinsics from /tf_static are relative to (default: base_link, else the IMU's "
        "frame_id, else the LiDAR's)");
    cmd->add_option("--groundtruth", o->groundtruth, "ground truth as a TUM or EuRoC trajectory file");
    cmd->add_option("--sync-hz", o->sync_hz, "resample every sensor to this frame rate (0: off)")
        ->capture_default_str();
    cmd->parse_complete_callback([o] { // before any output is opened
        datasets::check_options(*o);
    });
    return conversion(cmd, o, invocation, datasets::convert_rosbag);
}

} // namespace

std::vector<Subcommand> add_bags(CLI::App& app, const Invocation& invocation) {
    std::vector<Subcommand> out;
    for (const auto& [name, what] : std::vector<std::pair<std::string, std::string>>{
             {"rosbag", "a ROS 1 bag: PointCloud2, Image, Imu and pose topics chosen by flags"},
             {"newer-college", "a Newer College ROS 1 bag (Ouster, camera and IMU topics by default)"},
             {"darpa-subt", "a DARPA SubT ROS 1 bag (Velodyne/Ouster, camera, IMU, odometry by default)"}})
        out.push_back(add_bag(app, invocation, name, what));
    return out;
}

} // namespace slamfuse::convert_tool
