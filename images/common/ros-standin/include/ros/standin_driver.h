#pragma once
// Helpers for an adapter's ROS side, the driver of upstream's nodes on the stand-in (images/aloam,
// images/lego-loam): header-only and stateless, so the one-copy rule of standin.h does not concern them.
#include <Eigen/Geometry>
#include <nav_msgs/Odometry.h>
#include <ros/time.h>

#include <cstdint>
#include <cstdio>
#include <iostream>

namespace ros::standin {

/// Upstream's nodes print their progress with printf and std::cout, many lines a scan, and slamfuse's
/// protocol may own file descriptor 1: glibc's stdout is a variable (its manual says so), pointed at
/// /dev/null; std::cout stops writing.
inline void silence_stdout() {
    std::fflush(stdout);
    if (FILE* null = std::fopen("/dev/null", "w")) stdout = null;
    std::cout.setstate(std::ios::badbit);
}

/// The message stamp of `stamp_ns` nanoseconds since the epoch, exactly.
inline ros::Time time_of_ns(std::int64_t stamp_ns) {
    return ros::Time(static_cast<std::uint32_t>(stamp_ns / 1'000'000'000),
                     static_cast<std::uint32_t>(stamp_ns % 1'000'000'000));
}

/// An odometry message's pose: its child frame in its header's frame.
inline Eigen::Isometry3d pose_of(const nav_msgs::Odometry& odometry) {
    const auto& p = odometry.pose.pose;
    return Eigen::Translation3d(p.position.x, p.position.y, p.position.z) *
           Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
}

} // namespace ros::standin
