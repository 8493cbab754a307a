// The A-LOAM adapter: upstream's three ROS nodes (HKUST-Aerial-Robotics/A-LOAM e51f88c, BSD-style
// licence), each its own library, run as threads of this process on slamfuse's ROS stand-in
// (images/common/ros-standin) and served over the adapter protocol as the algorithm `aloam`.
//
// Lock step, per scan (README.md): process() publishes the scan on /velodyne_points and blocks in
// wait_until() until laserMapping publishes /aft_mapped_to_init with the scan's stamp. In between:
//   scanRegistration's thread, blocked in ros::spin, runs laserCloudHandler: five clouds out;
//   laserOdometry's thread, blocked in Rate::sleep (which waits for a message), runs its loop once:
//     /laser_odom_to_init and three clouds out (mapping_skip_frame 1: every scan goes to mapping);
//   laserMapping's main thread, in ros::spin, queues them; its process thread (upstream's, polling every
//     2 ms) maps the scan and publishes /aft_mapped_to_init.
// The next scan is published only then, so no queue holds more than one scan and nothing is dropped
// (laserMapping's "drop lidar frame" never runs); every node sees the same messages in the same order
// whatever the threads' timing, and Ceres solves on one thread: the run is deterministic.
//
// Parameters: the nodes' ROS parameters under their names, with the values of upstream's launch file for
// the stream's beams (launch/aloam_velodyne_{VLP_16,HDL_32,HDL_64}.launch): scan_line (16, 32 or 64, the
// only ones scanRegistration knows; auto: the stream's beams), minimum_range (0.3 m; 5 m for 64 beams),
// mapping_line_resolution (0.2 m; 0.4), mapping_plane_resolution (0.4 m; 0.8).
// Answers T_world_body = T_body_lidar T_world_lidar T_body_lidar^-1 at the record's stamp, T_world_lidar
// laserMapping's pose (world: the first scan's LiDAR frame; upstream does not deskew, DISTORTION 0).
#include "algorithm/registry.hpp"
#include "run/adapter.hpp"
#include "stream/eigen_pose.hpp"

#include <nav_msgs/Odometry.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>
#include <ros/standin.h>
#include <sensor_msgs/PointCloud2.h>

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

// The nodes' mains, renamed when their libraries were built (adapter/CMakeLists.txt).
int aloam_scan_registration_main(int argc, char** argv);
int aloam_laser_odometry_main(int argc, char** argv);
int aloam_laser_mapping_main(int argc, char** argv);

using namespace slamfuse;

namespace {

struct Config {
    std::optional<double> scan_line;                // 16, 32 or 64; empty: the stream's beams
    std::optional<double> minimum_range;            // metres; empty: the launch file's
    std::optional<double> mapping_line_resolution;  // metres; empty: the launch file's
    std::optional<double> mapping_plane_resolution; // metres; empty: the launch file's
};

/// laserMapping's latest /aft_mapped_to_init, written in its thread under the stand-in's progress lock.
struct MappedPose {
    ros::Time stamp;
    Eigen::Isometry3d T_world_lidar = Eigen::Isometry3d::Identity();
    bool any = false;
};

class AloamAdapter final : public algorithm::Algorithm {
  public:
    explicit AloamAdapter(Config config) : config_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        if (sensors.size() != 1)
            throw std::invalid_argument("aloam takes exactly one LiDAR; the stream describes " +
                                        std::to_string(sensors.size()));
        const stream::SensorInfo& lidar = sensors.begin()->second;
        const double lines = config_.scan_line.value_or(lidar.beams);
        if (lines != 16 && lines != 32 && lines != 64)
            throw std::invalid_argument("A-LOAM's scanRegistration knows 16, 32 and 64 scan lines; " +
                                        std::string(config_.scan_line ? "scan_line is " : "the LiDAR has ") +
                                        std::to_string(static_cast<int>(lines)) + " (set --param scan_line)");
        static bool started = false; // the nodes keep their state in globals: one set of them a process
        if (started) throw std::logic_error("A-LOAM's nodes run once per adapter process");
        started = true;
        const bool hdl64 = lines == 64; // aloam_velodyne_HDL_64.launch; the 16 and 32 files agree
        ros::standin::set_param("scan_line", lines);
        ros::standin::set_param("minimum_range", config_.minimum_range.value_or(hdl64 ? 5.0 : 0.3));
        ros::standin::set_param("mapping_skip_frame", 1);
        ros::standin::set_param("mapping_line_resolution",
                                config_.mapping_line_resolution.value_or(hdl64 ? 0.4 : 0.2));
        ros::standin::set_param("mapping_plane_resolution",
                                config_.mapping_plane_resolution.value_or(hdl64 ? 0.8 : 0.4));
        T_body_lidar_ = stream::to_isometry(lidar.T_body_sensor);

        // Upstream prints its progress with printf and std::cout, many lines a scan; the protocol may own
        // file descriptor 1. glibc's stdout is a variable (its manual says so): it goes to /dev/null.
        std::fflush(stdout);
        if (FILE* null = std::fopen("/dev/null", "w")) stdout = null;
        std::cout.setstate(std::ios::badbit);

        ros::standin::listen(
            "/aft_mapped_to_init", typeid(nav_msgs::Odometry), [this](const ros::standin::Message& message) {
                const auto& odometry = *static_cast<const nav_msgs::Odometry*>(message.get());
                const auto& p = odometry.pose.pose;
                mapped_.stamp = odometry.header.stamp;
                mapped_.T_world_lidar =
                    Eigen::Translation3d(p.position.x, p.position.y, p.position.z) *
                    Eigen::Quaterniond(p.orientation.w, p.orientation.x, p.orientation.y, p.orientation.z);
                mapped_.any = true;
            });
        ros::standin::start_node("scanRegistration", aloam_scan_registration_main);
        ros::standin::start_node("laserOdometry", aloam_laser_odometry_main);
        ros::standin::start_node("laserMapping", aloam_laser_mapping_main);
        if (const std::string fault = ros::standin::wait_for_nodes(3); !fault.empty())
            throw std::runtime_error("A-LOAM's nodes did not start: " + fault);
    }

    algorithm::Output process(const stream::Record& record) override {
        const auto cloud = stream::decode<stream::PointCloud>(record);
        if (cloud.points.empty()) // scanRegistration reads the first and the last point unchecked
            throw std::invalid_argument("an empty scan (A-LOAM's scanRegistration would read past it)");
        pcl::PointCloud<pcl::PointXYZI> scan;
        scan.reserve(cloud.points.size());
        for (const stream::Point& p : cloud.points) {
            pcl::PointXYZI q;
            q.x = p.x, q.y = p.y, q.z = p.z, q.intensity = p.intensity;
            scan.push_back(q);
        }
        auto message = boost::make_shared<sensor_msgs::PointCloud2>();
        pcl::toROSMsg(scan, *message);
        message->header.frame_id = "/velodyne";
        message->header.stamp.sec = static_cast<std::uint32_t>(record.header.stamp_ns / 1'000'000'000);
        message->header.stamp.nsec = static_cast<std::uint32_t>(record.header.stamp_ns % 1'000'000'000);
        const ros::Time stamp = message->header.stamp;
        ros::standin::publish("/velodyne_points", typeid(sensor_msgs::PointCloud2), message);
        const std::string fault =
            ros::standin::wait_until([&] { return mapped_.any && mapped_.stamp == stamp; });
        if (!fault.empty()) throw std::runtime_error("A-LOAM failed: " + fault);
        return {stream::to_pose(stream::body_motion(T_body_lidar_, mapped_.T_world_lidar)), {}};
    }

  private:
    Config config_;
    MappedPose mapped_;
    Eigen::Isometry3d T_body_lidar_ = Eigen::Isometry3d::Identity();
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<Config>(
    "aloam", "A-LOAM itself (HKUST-Aerial-Robotics/A-LOAM e51f88c, its three ROS nodes in their own image)",
    {{stream::SensorKind::Lidar, true, "one 16-, 32- or 64-beam LiDAR, points in scan order"}},
    algorithm::ParamTable<Config>()
        .number_or_auto("scan_line", &Config::scan_line, algorithm::between(16, 64),
                        "16, 32 or 64; auto: the stream's beam count")
        .number_or_auto("minimum_range", &Config::minimum_range, algorithm::at_least(0),
                        "metres, nearer points dropped; auto: 0.3 (5 for 64 lines), upstream's launch files")
        .number_or_auto("mapping_line_resolution", &Config::mapping_line_resolution, algorithm::above(0),
                        "metres, the corner map's voxel; auto: 0.2 (0.4 for 64 lines)")
        .number_or_auto("mapping_plane_resolution", &Config::mapping_plane_resolution, algorithm::above(0),
                        "metres, the surface map's voxel; auto: 0.4 (0.8 for 64 lines)"),
    [](const Config& c) { return std::make_unique<AloamAdapter>(c); }));

} // namespace

int main(int argc, char** argv) {
    const int code = run::adapter_main("aloam-adapter", argc, argv);
    // The node threads never end (laserMapping's process thread loops for ever and its std::thread is never
    // joined): leave without running static destructors under them. The protocol's records are written.
    std::fflush(nullptr);
    std::_Exit(code);
}
