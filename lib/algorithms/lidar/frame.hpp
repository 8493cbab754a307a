#pragma once
// The LiDAR front end shared by kiss, loam and the PCL baselines: a scan as plain vectors (finite points
// only), the odometry interface each method implements, and the slam-run Algorithm around it that converts
// poses between the sensor and the body frame and reports lost frames as events.
#include "algorithm/algorithm.hpp"

#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::algorithms::lidar {

/// One scan in the sensor frame. `times` are seconds relative to the stamp (all 0 when the stream has
/// none), `rings` the laser index when known.
struct Scan {
    double stamp_s = 0;
    std::vector<Eigen::Vector3d> points;
    std::vector<double> times;
    std::vector<std::uint16_t> rings;
    bool has_times = false;
};

/// What a method answers for one scan: its pose T_world_sensor (world = the first scan's sensor frame), or
/// why the scan was lost. `reinitialised`: the method started a new map at this scan.
struct Tracked {
    std::optional<Eigen::Isometry3d> pose;
    std::string lost_reason;
    bool reinitialised = false;
};

class Odometry {
  public:
    virtual ~Odometry() = default;
    virtual Tracked track(const Scan& scan) = 0;
};

using OdometryFactory = std::function<std::unique_ptr<Odometry>(const stream::SensorInfo& lidar)>;

/// Copies a point-cloud record into a Scan, dropping non-finite points. A positive
/// `vertical_correction_deg` tilts every point away from the horizontal plane by that angle (KITTI's
/// HDL-64E scans: docs/algorithms-lidar.md).
Scan read_scan(const stream::Record& record, double vertical_correction_deg);

/// The correction to apply for this sensor: `degrees` when given, else 0.205 degrees when the sensor is
/// KITTI's Velodyne HDL-64E (SensorInfo extra "model") and 0 otherwise.
double vertical_correction_for(const stream::SensorInfo& lidar, std::optional<double> degrees);

/// The slam-run algorithm around an Odometry: one LiDAR, poses as T_world_body with the world the body
/// frame at the first scan, events Initialised / TrackingLost (with the reason) / Relocalised.
std::unique_ptr<algorithm::Algorithm> make_lidar_algorithm(OdometryFactory factory,
                                                           std::optional<double> vertical_correction_deg);

} // namespace slamfuse::algorithms::lidar
