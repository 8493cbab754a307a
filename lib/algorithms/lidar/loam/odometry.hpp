#pragma once
// loam: LOAM (Zhang & Singh, "LOAM: Lidar Odometry and Mapping in Real-time", RSS 2014) in the form of its
// lightweight scan-to-map variants, from the papers. Per scan: range filter, deskew to the middle of the
// sweep with the constant velocity (when the stream has per-point times), rings (rings.hpp), edge and
// planar features (features.hpp, then voxel-filtered), prediction by the constant-velocity model,
// point-to-line / point-to-plane Gauss-Newton against the local edge and plane maps (registration.hpp),
// then the features join the maps (feature_map.hpp) and the motion model takes the pose.
#include "algorithms/lidar/frame.hpp"
#include "algorithms/lidar/loam/feature_map.hpp"
#include "algorithms/lidar/loam/features.hpp"
#include "algorithms/lidar/loam/registration.hpp"
#include "algorithms/lidar/loam/rings.hpp"
#include "algorithms/lidar/motion_model.hpp"

namespace slamfuse::algorithms::loam {

struct LoamConfig {
    double max_range = 100.0; // metres; also the radius of the local map around the sensor
    double min_range = 0.0;
    bool deskew = true;
    int deskew_passes = 1;    // deskew, extract and register again with the velocity of the registered step
    double edge_voxel = 0.2;  // metres; the scan's edge points and the edge map, one point per voxel
    double plane_voxel = 0.4; // metres; the same for planar points
    double map_cell = 2.0;    // metres; the cells of the maps' neighbour search
    FeatureConfig features;
    RegistrationSettings registration;
    RingSpec rings;
    std::size_t min_edges = 10, min_planes = 50; // fewer features: the scan is lost
    double min_match_ratio = 0.5; // of the features with an accepted line or plane; below: lost (a jump)
    double sparse_distance = 2.0; // metres; the neighbour radius of a second try when too few matched
    int lost_before_restart = 3;  // consecutive lost scans after which a new map starts
};

class LoamOdometry final : public lidar::Odometry {
  public:
    explicit LoamOdometry(LoamConfig config);
    lidar::Tracked track(const lidar::Scan& scan) override;

  private:
    void restart(const Eigen::Isometry3d& pose, const Features& features, double stamp);
    void add_to_map(const Features& features, const Eigen::Isometry3d& pose);

    LoamConfig config_;
    FeatureMap edge_map_, plane_map_;
    lidar::MotionModel motion_;
    bool has_velocity_ = false; // a scan was registered since the last (re)start
    int lost_in_row_ = 0;
};

} // namespace slamfuse::algorithms::loam
