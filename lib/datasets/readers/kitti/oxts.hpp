#pragma once
// KITTI raw OXTS (GPS/INS) packets and their conversion to poses, as the KITTI raw devkit's
// convertOxtsToPose.m does it.
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// The 30 values of one oxts/data/NNNNNNNNNN.txt (see oxts/dataformat.txt); we use the first 6 and the rates.
struct OxtsPacket {
    double lat = 0, lon = 0, alt = 0;    // degrees, degrees, metres
    double roll = 0, pitch = 0, yaw = 0; // radians
    double ax = 0, ay = 0, az = 0;       // m/s^2, vehicle frame (x forward, y left, z up)
    double wx = 0, wy = 0, wz = 0;       // rad/s, vehicle frame
};
OxtsPacket read_oxts(const std::string& path);

/// Devkit conversion (the pose of the OXTS/IMU frame, relative to the first packet):
///   scale = cos(lat_0 pi / 180), r = 6378137 m
///   t = (scale r lon pi / 180,  scale r ln tan((90 + lat) pi / 360),  alt)      (Mercator)
///   R = Rz(yaw) Ry(pitch) Rx(roll)
///   T_i = [R t]  ->  pose_i = T_0^-1 T_i
std::vector<Eigen::Isometry3d> oxts_to_poses(const std::vector<OxtsPacket>& packets);

} // namespace slamfuse::datasets
