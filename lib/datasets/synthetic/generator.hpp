#pragma once
// slam-convert synthetic: a known trajectory through a procedural scene, with LiDAR, RGB-D, stereo and IMU.
// Body frame: x forward, y left, z up, at the trajectory's height; sensor mounts are fixed (extrinsics()).
#include "datasets/common/convert.hpp"
#include "datasets/synthetic/imu.hpp"
#include "datasets/synthetic/render.hpp"
#include "datasets/synthetic/scene.hpp"
#include "datasets/synthetic/trajectory.hpp"

namespace slamfuse::datasets::synthetic {

struct GeneratorConfig {
    std::uint64_t frames = 100;
    std::uint64_t seed = 1;
    double rate_hz = 10;
    bool lidar = true, rgbd = true, stereo = false, imu = true;
    TrajectoryConfig trajectory;
    LidarConfig lidar_config;
    CameraConfig camera;
    ImuConfig imu_config;
    double stereo_baseline = 0.3; // m
    double camera_yaw_deg = 0; // cameras turned about the body's z axis (90: looking left, the pair beside)
};

/// "lidar,rgbd,stereo,imu" (any subset) into the config's switches; throws std::invalid_argument.
void set_sensors(GeneratorConfig& config, const std::string& list);

/// The camera of `slam-convert synthetic`: the principal point at the image centre, the focal length for a
/// 65 deg horizontal field of view (fx = fy = width / (2 tan 32.5 deg)).
void use_default_view(CameraConfig& camera);

/// Mounts: T_body_sensor of the LiDAR (1 m above the body), the RGB-D camera (0.3 m ahead, 0.5 m up, looking
/// forward; optical frame x right, y down, z forward), and the stereo cameras (left, right) beside it; with
/// camera_yaw_deg, the cameras' orientations and the pair's baseline turned about the body's z axis (the
/// RGB-D camera's centre stays put).
struct Mounts {
    Eigen::Isometry3d lidar, camera, left, right;
};
Mounts mounts(const GeneratorConfig& config);

/// Writes the whole sequence (ground truth of the body at every frame).
ConvertReport generate(const GeneratorConfig& config, ConvertContext& out);

} // namespace slamfuse::datasets::synthetic
