#pragma once
// Calibration of a ROS 1 bag's sensors: camera intrinsics from a sensor_msgs/CameraInfo topic, and each
// sensor's T_body_sensor from /tf_static (tf2_msgs/TFMessage) between the body frame and the frame_id
// of the sensor's messages. Rules: docs/datasets.md, "ROS 1 bags", Calibration.
#include "bag/transforms.hpp"
#include "datasets/common/convert.hpp"

#include <optional>
#include <string>

namespace slamfuse::datasets {

struct BagCalibrationOptions {
    std::string lidar_topic, image_topic, imu_topic; // the chosen data topics (empty: none)
    std::string camera_info_topic;                   // empty: beside the image topic (camera_info_topic_for)
    std::string body_frame; // empty: base_link, else the IMU's, else the first sensor's
    std::string tf_topic = "/tf_static";
};

struct CameraCalibration {
    std::string topic;
    std::uint32_t width = 0, height = 0;
    std::array<double, 4> intrinsics{}; // fx, fy, cx, cy = K[0], K[4], K[2], K[5] (rectified: of P)
    std::string distortion_model;       // plumb_bob -> radtan, all-zero D or rectified -> none
    std::vector<double> distortion;
};

struct BagCalibration {
    std::string body_frame;
    bag::TransformTree tree;                              // the static transforms (empty without /tf_static)
    stream::Pose T_body_lidar, T_body_camera, T_body_imu; // identity when unknown (with a warning)
    std::optional<CameraCalibration> camera;
};

/// The CameraInfo topic beside an image topic: its namespace + "/camera_info", a trailing
/// "/compressed" (image_transport) dropped first: /cam/image_raw and /cam/image_raw/compressed ->
/// /cam/camera_info.
std::string camera_info_topic_for(const std::string& image_topic);

/// Throws DatasetError for a --camera-info-topic or --body-frame that the bag does not have, a CameraInfo
/// topic of another type or without messages; a missing default topic or frame is a warning.
BagCalibration read_bag_calibration(const bag::Bag& bag, const BagCalibrationOptions& options,
                                    ConvertReport& report);

} // namespace slamfuse::datasets
