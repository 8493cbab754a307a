#pragma once
// Sensors by ray casting into the scene: a spinning LiDAR and pinhole cameras (colour, depth, gray).
#include "datasets/synthetic/random.hpp"
#include "datasets/synthetic/scene.hpp"
#include "stream/records.hpp"

#include <Eigen/Geometry>
#include <functional>
#include <vector>

namespace slamfuse::datasets::synthetic {

struct LidarConfig {
    std::uint32_t beams = 32;     // 16, 32 or 64
    std::uint32_t columns = 1024; // azimuth steps a revolution
    double fov_up_deg = 15, fov_down_deg = -15;
    double max_range = 100, min_range = 0.5;
    double range_noise = 0.02; // m, standard deviation
    double period = 0.1;       // s a revolution
};

/// One sweep. Column c (azimuth a_c = 2 pi c / columns, counter-clockwise from forward) is measured at
/// time c / columns * period after `t0`, from the sensor pose at that time (motion distortion as in a real
/// sensor); each point is in the sensor frame of its own time, its `time` field that offset. Beam b has
/// elevation fov_down + b (fov_up - fov_down) / (beams - 1); ring = b (0 = lowest).
/// `sensor_pose(t)` gives T_world_sensor.
std::vector<stream::Point> render_lidar(const Scene& scene, const LidarConfig& config,
                                        const std::function<Eigen::Isometry3d(double)>& sensor_pose,
                                        double t0, Random& noise);

struct CameraConfig {
    std::uint32_t width = 320, height = 240;
    double fx = 250, fy = 250, cx = 159.5, cy = 119.5;
    double max_range = 60;
    double depth_scale = 1000; // Depth16 units per metre (mm); 0 = no return
    int supersampling = 2;     // rays per pixel side averaged for intensity (1 = point sampling)
};

/// Pinhole camera (optical frame: x right, y down, z forward) at T_world_camera. Fills any of the outputs
/// that are non-null: rgb (3 bytes a pixel, texture times material colour), gray (1 byte), both the mean of
/// supersampling^2 rays spread evenly over the pixel; depth (z in depth_scale units of the ray through the
/// pixel centre, 0 where nothing is within max_range).
void render_camera(const Scene& scene, const CameraConfig& config, const Eigen::Isometry3d& T_world_camera,
                   std::vector<std::uint8_t>* rgb, std::vector<std::uint8_t>* gray,
                   std::vector<std::uint16_t>* depth);

} // namespace slamfuse::datasets::synthetic
