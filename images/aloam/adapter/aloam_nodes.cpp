// The ROS side of the aloam adapter (aloam_nodes.hpp, the lock step in aloam_adapter.cpp's comment): the
// nodes' mains on the ROS stand-in, a scan published as upstream's kittiHelper would, the mapped pose read
// from the topic upstream's RViz shows.
#include "aloam_nodes.hpp"

#include <nav_msgs/Odometry.h>
#include <pcl_conversions/pcl_conversions.h>
#include <ros/standin.h>
#include <ros/standin_driver.h>
#include <sensor_msgs/PointCloud2.h>

#include <boost/make_shared.hpp>

#include <cmath>

#include <stdexcept>

// The nodes' mains, renamed when their libraries were built (adapter/CMakeLists.txt).
int aloam_scan_registration_main(int argc, char** argv);
int aloam_laser_odometry_main(int argc, char** argv);
int aloam_laser_mapping_main(int argc, char** argv);

namespace aloam {

namespace {

/// laserMapping's latest /aft_mapped_to_init, stored in its thread under the stand-in's progress lock.
struct MappedPose {
    ros::Time stamp;
    Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();
    bool any = false;
};
MappedPose mapped;

} // namespace

void start_nodes(const NodeParams& params) {
    static bool started = false; // the nodes keep their state in globals: one set of them a process
    if (started) throw std::logic_error("A-LOAM's nodes run once per adapter process");
    started = true;
    ros::standin::set_param("scan_line", params.scan_line);
    ros::standin::set_param("minimum_range", params.minimum_range);
    ros::standin::set_param("mapping_skip_frame", 1); // every scan mapped (all of upstream's launch files)
    ros::standin::set_param("mapping_line_resolution", params.mapping_line_resolution);
    ros::standin::set_param("mapping_plane_resolution", params.mapping_plane_resolution);

    ros::standin::silence_stdout();

    ros::standin::listen("/aft_mapped_to_init", typeid(nav_msgs::Odometry),
                         [](const ros::standin::Message& m) {
                             const auto& odometry = *static_cast<const nav_msgs::Odometry*>(m.get());
                             mapped.stamp = odometry.header.stamp;
                             mapped.T_world_lidar = ros::standin::pose_of(odometry);
                             mapped.any = true;
                         });
    ros::standin::start_node("scanRegistration", aloam_scan_registration_main);
    ros::standin::start_node("laserOdometry", aloam_laser_odometry_main);
    ros::standin::start_node("laserMapping", aloam_laser_mapping_main);
    if (const std::string fault = ros::standin::wait_for_nodes(3); !fault.empty())
        throw std::runtime_error("A-LOAM's nodes did not start: " + fault);
}

Eigen::Isometry3d map_scan(const pcl::PointCloud<pcl::PointXYZI>& scan, std::int64_t stamp_ns) {
    auto message = boost::make_shared<sensor_msgs::PointCloud2>();
    pcl::toROSMsg(scan, *message);
    message->header.frame_id = "/velodyne";
    const ros::Time stamp = ros::standin::time_of_ns(stamp_ns);
    message->header.stamp = stamp;
    ros::standin::publish("/velodyne_points", typeid(sensor_msgs::PointCloud2), message);
    // laserOdometry and laserMapping pass the stamp on through toSec() and fromSec(): a 1.3e9 s stamp
    // comes back within a microsecond, not to the nanosecond.
    const std::string fault = ros::standin::wait_until(
        [&] { return mapped.any && std::abs((mapped.stamp - stamp).toSec()) < 1e-6; });
    if (!fault.empty()) throw std::runtime_error("A-LOAM failed: " + fault);
    return mapped.T_world_lidar;
}

} // namespace aloam
