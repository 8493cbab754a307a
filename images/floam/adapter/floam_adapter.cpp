// The F-LOAM adapter: upstream's ROS-free classes (wh200720041/floam 76e9b02, BSD-style licence) served
// over slamfuse's adapter protocol as the algorithm `floam`. Per scan it does what upstream's two nodes do
// (src/laserProcessingNode.cpp, src/odomEstimationNode.cpp) without ROS in between:
//   LaserProcessingClass::featureExtraction(scan) -> edge, surf points;
//   OdomEstimationClass::initMapWithPoints (first scan) / updatePointsToMap (the rest);
//   odom = T_world_lidar, the world its first scan's LiDAR frame.
// Parameters are the nodes' ROS parameters under their names, with the values of upstream's KITTI launch
// file (launch/floam.launch): scan_line 64 (auto: the stream's beam count), scan_period 0.1 s (auto: 1 /
// the stream's rate), vertical_angle 2, max_dis 90, min_dis 3, map_resolution 0.4 (the node's default).
// Answers T_world_body = T_body_lidar T_world_lidar T_body_lidar^-1 at the record's stamp (upstream does not
// deskew: its pose is the scan's).
#include "algorithm/registry.hpp"
#include "run/adapter.hpp"
#include "stream/eigen_pose.hpp"

#include "laserProcessingClass.h"
#include "loam_scan.hpp"
#include "odomEstimationClass.h"

#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

using namespace slamfuse;

namespace {

struct Config {
    std::optional<double> scan_line;      // 16, 32 or 64; empty: the stream's beams
    std::optional<double> scan_period;    // seconds; empty: 1 / the stream's rate
    double vertical_angle = 2.0;          // degrees
    double max_dis = 90.0, min_dis = 3.0; // metres (launch/floam.launch)
    double map_resolution = 0.4;          // metres
};

class FloamAdapter final : public algorithm::Algorithm {
  public:
    explicit FloamAdapter(Config config) : config_(config) {}

    void init(const std::map<std::uint16_t, stream::SensorInfo>& sensors) override {
        const stream::SensorInfo& lidar = loam_scan::the_lidar(sensors, "floam");
        const int lines = loam_scan::scan_lines(lidar, config_.scan_line, "F-LOAM's feature extraction");
        const double period = config_.scan_period.value_or(lidar.rate_hz > 0 ? 1.0 / lidar.rate_hz : 0.1);
        lidar::Lidar param;
        param.setScanPeriod(period);
        param.setVerticalAngle(config_.vertical_angle);
        param.setLines(lines);
        param.setMaxDistance(config_.max_dis);
        param.setMinDistance(config_.min_dis);
        processing_.init(param);
        odometry_.init(param, config_.map_resolution);
        T_body_lidar_ = stream::to_isometry(lidar.T_body_sensor);
    }

    algorithm::Output process(const stream::Record& record) override {
        const auto cloud = stream::decode<stream::PointCloud>(record);
        pcl::PointCloud<pcl::PointXYZI>::Ptr scan(
            new pcl::PointCloud<pcl::PointXYZI>(loam_scan::to_pcl(cloud)));
        pcl::PointCloud<pcl::PointXYZI>::Ptr edge(new pcl::PointCloud<pcl::PointXYZI>());
        pcl::PointCloud<pcl::PointXYZI>::Ptr surf(new pcl::PointCloud<pcl::PointXYZI>());
        processing_.featureExtraction(scan, edge, surf);
        if (first_) {
            odometry_.initMapWithPoints(edge, surf);
            first_ = false;
        } else {
            odometry_.updatePointsToMap(edge, surf);
        }
        return {stream::to_pose(stream::body_motion(T_body_lidar_, odometry_.odom)), {}};
    }

  private:
    Config config_;
    LaserProcessingClass processing_;
    OdomEstimationClass odometry_;
    Eigen::Isometry3d T_body_lidar_ = Eigen::Isometry3d::Identity();
    bool first_ = true;
};

SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe<Config>(
    "floam", "F-LOAM itself (wh200720041/floam 76e9b02, upstream's classes in their own image)",
    {{stream::SensorKind::Lidar, true, "one 16-, 32- or 64-beam LiDAR, points in scan order"}},
    algorithm::ParamTable<Config>()
        .number_or_auto("scan_line", &Config::scan_line, algorithm::between(16, 64),
                        "16, 32 or 64; auto: the stream's beam count")
        .number_or_auto("scan_period", &Config::scan_period, algorithm::above(0),
                        "seconds; auto: 1 / the rate")
        .number("vertical_angle", &Config::vertical_angle, algorithm::any(), "degrees (upstream's parameter)")
        .number("max_dis", &Config::max_dis, algorithm::above(0), "metres; farther points are dropped")
        .number("min_dis", &Config::min_dis, algorithm::at_least(0), "metres; nearer points are dropped")
        .number("map_resolution", &Config::map_resolution, algorithm::above(0),
                "metres; the edge map's voxel (the surface map's is twice it)"),
    [](const Config& c) { return std::make_unique<FloamAdapter>(c); }));

} // namespace

int main(int argc, char** argv) {
    return run::adapter_main("floam-adapter", argc, argv);
}
