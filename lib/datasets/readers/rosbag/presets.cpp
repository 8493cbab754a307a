// The default topics of the datasets recorded as ROS 1 bags.
#include "datasets/readers/rosbag/rosbag.hpp"

#include <stdexcept>

namespace slamfuse::datasets {

RosbagTopics default_topics(const std::string& dataset) {
    if (dataset == "rosbag") return {};
    // Newer College (2020: Ouster OS1-64 driver `os1_cloud_node`, RealSense D435i; 2021 extension:
    // `os_cloud_node`, Alphasense cameras as JPEG CompressedImage). Sources: docs/datasets.md.
    if (dataset == "newer-college")
        return {"/os1_cloud_node/points|/os_cloud_node/points",
                "/camera/infra1/image_rect_raw|/alphasense_driver_ros/cam0/compressed|"
                "/alphasense_driver_ros/cam0",
                "/os1_cloud_node/imu|/os_cloud_node/imu|/alphasense_driver_ros/imu", "", ""};
    // DARPA SubT: the Army Research Laboratory's Tunnel/Urban Circuit reference bags name topics under the
    // robot's namespace (/ROBOT/lidar_points from the Ouster OS1-64, /ROBOT/imu/data from the Microstrain,
    // /ROBOT/multisense/left/image_rect_color/compressed), with no ground-truth pose topic (the platform's
    // /ROBOT/odom is odometry, not ground truth). Other teams' Velodyne bags: velodyne_points. Sources:
    // docs/datasets.md.
    if (dataset == "darpa-subt")
        return {"*/lidar_points|*/velodyne_points|*/os1_cloud_node/points|*/os_cloud_node/points",
                "*/multisense/left/image_rect_color/compressed|*/multisense/left/image_rect_color",
                "*/imu/data", "", ""};
    throw std::invalid_argument("unknown bag dataset '" + dataset + "'");
}

} // namespace slamfuse::datasets
