#pragma once
// LeGO-LOAM's four nodes behind a plain interface (lego_nodes.cpp): the ROS side of the adapter, compiled as
// C++17 because Debian's ROS message headers use std::allocator<T>::rebind, which C++20 removed.
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <vector>

namespace lego {

/// The sensor's constants of upstream's utility.h, and its two switches, as ROS parameters (README.md).
struct NodeParams {
    int N_SCAN = 16;
    int Horizon_SCAN = 1800;
    double ang_res_x = 0.2;
    double ang_res_y = 2.0;
    double ang_bottom = 15.1;
    int groundScanInd = 7;
    bool useCloudRing = true;
    bool loopClosureEnableFlag = false;
};

/// A point as imageProjection takes it (its PointXYZIR): `ring` its row, 0 the lowest beam.
struct ScanPoint {
    float x, y, z, intensity;
    std::uint16_t ring;
};

/// Sets the parameters and starts imageProjection, featureAssociation, mapOptimization and transformFusion
/// on threads of their own, once a process; returns when all four wait for messages. Throws
/// std::runtime_error if a node failed.
void start_nodes(const NodeParams& params);

/// Publishes `scan` on /velodyne_points with the stamp `stamp_ns`, waits until the four nodes are done
/// with it, and returns transformFusion's /integrated_to_init of that stamp as T_world_lidar (LiDAR axes,
/// the world the first scan's LiDAR frame); empty when there is none (featureAssociation publishes no
/// odometry for the first scan: it initialises on it). Throws std::runtime_error (the node's fault) if a
/// node failed.
std::optional<Eigen::Isometry3d> process_scan(const std::vector<ScanPoint>& scan, std::int64_t stamp_ns);

/// One key pose of mapOptimization (cloudKeyPoses6D) in LiDAR axes: its scan's stamp (seconds, as
/// upstream keeps it) and T_world_lidar.
struct KeyPose {
    double stamp_s;
    Eigen::Isometry3d T_world_lidar;
};
/// mapOptimization's key poses as they are now (after its last correction); call between scans.
std::vector<KeyPose> key_poses();

/// LeGO's camera axes (x_c, y_c, z_c) = (y, z, x) of the LiDAR's: a pose in them as the LiDAR's.
Eigen::Isometry3d lidar_from_camera_axes(const Eigen::Isometry3d& T_camera_axes);

} // namespace lego
