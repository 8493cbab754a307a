#pragma once
// A-LOAM's three nodes behind a plain interface (aloam_nodes.cpp): the ROS side of the adapter, compiled as
// C++17 because Debian's ROS message headers use std::allocator<T>::rebind, which C++20 removed.
#include <Eigen/Geometry>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>

namespace aloam {

/// The nodes' ROS parameters (upstream's launch files: README.md).
struct NodeParams {
    int scan_line = 64;
    double minimum_range = 5.0;
    double mapping_line_resolution = 0.4;
    double mapping_plane_resolution = 0.8;
};

/// Sets the parameters and starts scanRegistration, laserOdometry and laserMapping on threads of their own,
/// once a process; returns when all three wait for messages. Throws std::runtime_error if a node failed.
void start_nodes(const NodeParams& params);

/// Publishes `scan` on /velodyne_points with the stamp `stamp_ns` and waits for laserMapping's
/// /aft_mapped_to_init of that stamp: T_world_lidar, the world the first scan's LiDAR frame. Throws
/// std::runtime_error (the node's fault) if a node failed instead.
Eigen::Isometry3d map_scan(const pcl::PointCloud<pcl::PointXYZI>& scan, std::int64_t stamp_ns);

} // namespace aloam
