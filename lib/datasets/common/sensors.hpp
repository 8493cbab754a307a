#pragma once
// The sensor descriptions every reader writes, built from what the dataset says about each sensor.
// A reader fills a description with designated initialisers and adds its dataset's own `extra` notes.
#include "datasets/common/image_file.hpp"
#include "stream/records.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::datasets {

struct CameraDescription {
    std::uint16_t id = 0;
    std::string name{};
    ImageShape shape; // Depth16 and Depth32F make a depth sensor, any other format a camera
    double rate_hz = 0;
    stream::Pose T_body_sensor{};
    std::string model = "pinhole";
    std::array<double, 4> intrinsics{}; // fx, fy, cx, cy in pixels; 0 = unknown
    std::string distortion_model{};     // "radtan", "equidistant", "none"; empty = unknown
    std::vector<double> distortion{};
    double depth_scale = 0; // depth: raw units per metre
};
stream::SensorInfo camera_sensor(const CameraDescription& camera);

/// A depth camera registered to `camera` (its intrinsics, mount and rate), with its own id, name, image
/// shape and depth scale.
stream::SensorInfo registered_depth_sensor(const stream::SensorInfo& camera, std::uint16_t id,
                                           const std::string& name, const ImageShape& shape,
                                           double depth_scale);

struct StereoPairDescription {
    std::uint16_t id = 0;
    std::string name = "stereo";
    double rate_hz = 0;
    std::uint16_t left = 0, right = 0;
    std::optional<double> baseline_m{};
};
stream::SensorInfo stereo_pair_sensor(const StereoPairDescription& pair);

struct LidarDescription {
    std::uint16_t id = 0;
    std::string name{};
    double rate_hz = 0;
    stream::Pose T_body_sensor{};
    std::uint32_t beams = 0;
    double fov_up_deg = 0, fov_down_deg = 0;
    double min_range = 0, max_range = 0; // m; 0 = unknown
};
stream::SensorInfo lidar_sensor(const LidarDescription& lidar);

/// Beams of a scan with rings: its largest ring + 1.
std::uint32_t beams_of(const std::vector<stream::Point>& scan);

/// Continuous-time noise densities as in Kalibr / EuRoC sensor.yaml; 0 = unknown.
struct ImuNoise {
    double gyro_noise = 0, gyro_random_walk = 0, accel_noise = 0, accel_random_walk = 0;
};
struct ImuDescription {
    std::uint16_t id = 0;
    std::string name{};
    double rate_hz = 0;
    stream::Pose T_body_sensor{};
    ImuNoise noise{};
};
stream::SensorInfo imu_sensor(const ImuDescription& imu);

/// Poses of the body.
struct GroundTruthDescription {
    std::uint16_t id = 0;
    std::string name = "groundtruth";
    double rate_hz = 0;
    std::string source{}; // where the poses come from; empty = not stated
};
stream::SensorInfo ground_truth_sensor(const GroundTruthDescription& gt);

} // namespace slamfuse::datasets
