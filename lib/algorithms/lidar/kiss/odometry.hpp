#pragma once
// KISS-ICP (Vizzo et al., "KISS-ICP: In Defense of Point-to-Point ICP", RA-L 2023), from the paper.
// Per scan: deskew with the constant-velocity model, range filter, subsample at 0.5 v (to update the map)
// and again at 1.5 v (to register), predict the pose with the constant velocity, register point-to-point
// against the voxel map within the adaptive threshold, update the threshold and the map.
// One real parameter, max_range; v = max_range / 100 and the rest follow the paper's constants.
#include "algorithms/lidar/frame.hpp"
#include "algorithms/lidar/kiss/adaptive_threshold.hpp"
#include "algorithms/lidar/kiss/registration.hpp"
#include "algorithms/lidar/motion_model.hpp"

namespace slamfuse::algorithms::kiss {

struct KissConfig {
    double max_range = 100.0;
    double min_range = 0.0;
    bool deskew = true;
    int deskew_passes = 1; // deskew and register again with the velocity of the registered step
    double voxel_size() const { return max_range / 100; }
    std::size_t max_points_per_voxel = 20;
    double initial_sigma = 2.0;    // metres, before any model deviation is known
    double min_motion = 0.1;       // metres; slower scans do not update the threshold
    double min_inlier_ratio = 0.7; // below it the scan does not overlap the map: lost (KITTI: 0.96-1.0)
    int lost_before_restart = 3;   // consecutive lost scans after which a new map starts
};

class KissOdometry final : public lidar::Odometry {
  public:
    explicit KissOdometry(KissConfig config);
    lidar::Tracked track(const lidar::Scan& scan) override;

  private:
    void restart(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& map_points, double stamp);

    KissConfig config_;
    lidar::VoxelMap map_;
    AdaptiveThreshold threshold_;
    lidar::MotionModel motion_;
    int lost_in_row_ = 0;
};

} // namespace slamfuse::algorithms::kiss
