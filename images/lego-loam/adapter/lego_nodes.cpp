// The ROS side of the lego-loam adapter (lego_nodes.hpp, the lock step in lego_loam_adapter.cpp's comment):
// the nodes' mains on the ROS stand-in, a scan published as a Velodyne driver would (PointXYZIR, with its
// ring), the pose read from the topic upstream's transformFusion answers with, the key poses from
// mapOptimization.
#include "lego_nodes.hpp"

#include <nav_msgs/Odometry.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl_conversions/pcl_conversions.h>
#include <ros/standin.h>
#include <ros/standin_driver.h>
#include <sensor_msgs/PointCloud2.h>

#include <boost/make_shared.hpp>

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

// The nodes' mains, renamed when their libraries were built (adapter/CMakeLists.txt), and mapOptimization's
// key poses (patches/0004: time, x, y, z, roll, pitch, yaw of cloudKeyPoses6D, in LeGO's camera axes).
int lego_image_projection_main(int argc, char** argv);
int lego_feature_association_main(int argc, char** argv);
int lego_map_optimization_main(int argc, char** argv);
int lego_transform_fusion_main(int argc, char** argv);
std::vector<std::array<double, 7>> lego_loam_key_poses();

namespace lego {

/// imageProjection's input point (upstream's PointXYZIR in utility.h, same fields).
struct EIGEN_ALIGN16 PointXYZIR {
    PCL_ADD_POINT4D
    PCL_ADD_INTENSITY;
    std::uint16_t ring;
    EIGEN_MAKE_ALIGNED_OPERATOR_NEW
};

} // namespace lego

POINT_CLOUD_REGISTER_POINT_STRUCT(lego::PointXYZIR,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity,
                                                                          intensity)(std::uint16_t, ring,
                                                                                     ring))

namespace lego {

namespace {

/// transformFusion's latest /integrated_to_init, stored in its thread under the stand-in's progress lock.
struct FusedPose {
    ros::Time stamp;
    Eigen::Isometry3d T_camera_axes = Eigen::Isometry3d::Identity();
    bool any = false;
};
FusedPose fused;

void set_flag(const char* name, bool value) {
    ros::standin::set_param(name, std::string(value ? "true" : "false"));
}

} // namespace

Eigen::Isometry3d lidar_from_camera_axes(const Eigen::Isometry3d& T_camera_axes) {
    Eigen::Matrix3d
        P; // p_camera = P p_lidar: x_c = y, y_c = z, z_c = x (featureAssociation's adjustDistortion)
    P << 0, 1, 0, 0, 0, 1, 1, 0, 0;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = P.transpose() * T_camera_axes.linear() * P;
    T.translation() = P.transpose() * T_camera_axes.translation();
    return T;
}

void start_nodes(const NodeParams& params) {
    static bool started = false; // the nodes keep their state in globals: one set of them a process
    if (started) throw std::logic_error("LeGO-LOAM's nodes run once per adapter process");
    started = true;
    ros::standin::set_param("N_SCAN", params.N_SCAN);
    ros::standin::set_param("Horizon_SCAN", params.Horizon_SCAN);
    ros::standin::set_param("ang_res_x", params.ang_res_x);
    ros::standin::set_param("ang_res_y", params.ang_res_y);
    ros::standin::set_param("ang_bottom", params.ang_bottom);
    ros::standin::set_param("groundScanInd", params.groundScanInd);
    set_flag("useCloudRing", params.useCloudRing);
    set_flag("loopClosureEnableFlag", params.loopClosureEnableFlag);

    ros::standin::silence_stdout();

    ros::standin::listen("/integrated_to_init", typeid(nav_msgs::Odometry),
                         [](const ros::standin::Message& m) {
                             const auto& odometry = *static_cast<const nav_msgs::Odometry*>(m.get());
                             fused.stamp = odometry.header.stamp;
                             fused.T_camera_axes = ros::standin::pose_of(odometry);
                             fused.any = true;
                         });
    ros::standin::start_node("imageProjection", lego_image_projection_main);
    ros::standin::start_node("featureAssociation", lego_feature_association_main);
    ros::standin::start_node("mapOptimization", lego_map_optimization_main);
    ros::standin::start_node("transformFusion", lego_transform_fusion_main);
    if (const std::string fault = ros::standin::wait_for_nodes(4); !fault.empty())
        throw std::runtime_error("LeGO-LOAM's nodes did not start: " + fault);
}

std::optional<Eigen::Isometry3d> process_scan(const std::vector<ScanPoint>& scan, std::int64_t stamp_ns) {
    pcl::PointCloud<PointXYZIR> cloud;
    cloud.reserve(scan.size());
    for (const ScanPoint& p : scan) {
        PointXYZIR q;
        q.x = p.x, q.y = p.y, q.z = p.z, q.intensity = p.intensity, q.ring = p.ring;
        cloud.push_back(q);
    }
    cloud.is_dense = true; // the adapter has dropped non-finite points (imageProjection requires it)
    auto message = boost::make_shared<sensor_msgs::PointCloud2>();
    pcl::toROSMsg(cloud, *message);
    message->header.frame_id = "velodyne";
    const ros::Time stamp = ros::standin::time_of_ns(stamp_ns);
    message->header.stamp = stamp;
    ros::standin::publish("/velodyne_points", typeid(sensor_msgs::PointCloud2), message);
    // Every node waits again with nothing queued: the scan went through imageProjection,
    // featureAssociation, transformFusion and (when upstream maps it) mapOptimization.
    if (const std::string fault = ros::standin::wait_until_idle(); !fault.empty())
        throw std::runtime_error("LeGO-LOAM failed: " + fault);
    // featureAssociation and transformFusion copy the scan's header stamp: it comes back exactly.
    if (!fused.any || fused.stamp != stamp) return std::nullopt;
    return lidar_from_camera_axes(fused.T_camera_axes);
}

std::vector<KeyPose> key_poses() {
    std::vector<KeyPose> poses;
    for (const auto& [time, x, y, z, roll, pitch, yaw] : lego_loam_key_poses()) {
        // mapOptimization's own pclPointTogtsamPose3: Rot3::RzRyRx(yaw, roll, pitch), Point3(z, x, y), the
        // ISAM2 pose in LiDAR axes that the key pose was read from.
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        T.linear() = (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()) *
                      Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitX()))
                         .toRotationMatrix();
        T.translation() = Eigen::Vector3d(z, x, y);
        poses.push_back({time, T});
    }
    return poses;
}

} // namespace lego
