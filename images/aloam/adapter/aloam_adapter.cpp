// The A-LOAM adapter: upstream's three ROS nodes (HKUST-Aerial-Robotics/A-LOAM e51f88c, BSD-style
// licence), each its own library, run as threads of this process on slamfuse's ROS stand-in
// (images/common/ros-standin) and served over the adapter protocol as the algorithm `aloam`.
//
// Lock step, per scan (README.md): process(), through aloam::map_scan (aloam_nodes.cpp), publishes the
// scan on /velodyne_points and blocks in wait_until() until laserMapping publishes /aft_mapped_to_init
// with the scan's stamp. In between:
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

#include "aloam_nodes.hpp"
#include "loam_scan.hpp"

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>

using namespace slamfuse;

namespace {

struct Config {
    std::optional<double> scan_line;                // 16, 32 or 64; empty: the stream's beams
    std::optional<double> minimum_range;            // metres; empty: the launch file's
    std::optional<double> mapping_line_resolution;  // metres; empty: the launch file's
    std::optional<double> mapping_plane_resolution; // metres; empty: the launch file's
};

class AloamAdapter final : public algorithm::Algorithm {
  public:
    explicit AloamAdapter(Config config) : config_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        const stream::SensorInfo& lidar = loam_scan::the_lidar(sensors, "aloam");
        const int lines = loam_scan::scan_lines(lidar, config_.scan_line, "A-LOAM's scanRegistration");
        const bool hdl64 = lines == 64; // aloam_velodyne_HDL_64.launch; the VLP_16 and HDL_32 files agree
        aloam::NodeParams params;
        params.scan_line = lines;
        params.minimum_range = config_.minimum_range.value_or(hdl64 ? 5.0 : 0.3);
        params.mapping_line_resolution = config_.mapping_line_resolution.value_or(hdl64 ? 0.4 : 0.2);
        params.mapping_plane_resolution = config_.mapping_plane_resolution.value_or(hdl64 ? 0.8 : 0.4);
        T_body_lidar_ = stream::to_isometry(lidar.T_body_sensor);
        aloam::start_nodes(params);
    }

    algorithm::Output process(const stream::Record& record) override {
        const auto cloud = stream::decode<stream::PointCloud>(record);
        if (cloud.points.empty()) // scanRegistration reads the first and the last point unchecked
            throw std::invalid_argument("an empty scan (A-LOAM's scanRegistration would read past it)");
        const Eigen::Isometry3d T_world_lidar =
            aloam::map_scan(loam_scan::to_pcl(cloud), record.header.stamp_ns);
        return {stream::to_pose(stream::body_motion(T_body_lidar_, T_world_lidar)), {}};
    }

  private:
    Config config_;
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
