#include "algorithms/lidar/kiss/odometry.hpp"

#include "algorithms/lidar/deskew.hpp"
#include "algorithms/lidar/preprocess.hpp"

#include <string>

namespace slamfuse::algorithms::kiss {

using geometry::se3_exp;
using geometry::se3_log;
using lidar::deskewed;
using lidar::gather;
using lidar::mid_time;
using lidar::range_filter;
using lidar::Scan;
using lidar::Tracked;
using lidar::transformed;
using lidar::voxel_downsample_indices;

KissOdometry::KissOdometry(KissConfig config)
    : config_(config), map_(config.voxel_size(), config.max_range, config.max_points_per_voxel),
      threshold_(config.max_range, config.initial_sigma, config.min_motion) {}

void KissOdometry::restart(const Eigen::Isometry3d& pose, const std::vector<Eigen::Vector3d>& map_points,
                           double stamp) {
    map_.clear();
    threshold_.reset();
    motion_.reset(pose, stamp);
    lost_in_row_ = 0;
    map_.update(transformed(map_points, pose), pose.translation());
}

Tracked KissOdometry::track(const Scan& input) {
    const Scan filtered = range_filter(input, config_.min_range, config_.max_range);
    // Deskewed to the middle of the sweep; registered there; answered at the stamp (T_mid exp(-t_mid xi)).
    const double t_mid = config_.deskew ? mid_time(filtered) : 0;
    const double at = filtered.stamp_s + t_mid;
    const double v = config_.voxel_size();
    const std::vector<Eigen::Vector3d> points =
        config_.deskew ? deskewed(filtered, motion_.velocity, t_mid) : filtered.points;
    const std::vector<std::size_t> map_index = voxel_downsample_indices(points, 0.5 * v);
    std::vector<Eigen::Vector3d> map_points = gather(points, map_index);
    const std::vector<std::size_t> source_index = voxel_downsample_indices(map_points, 1.5 * v);
    std::vector<Eigen::Vector3d> source = gather(map_points, source_index);
    Tracked out;
    if (source.size() < 10) {
        ++lost_in_row_;
        out.lost_reason = std::to_string(filtered.points.size()) + " of " +
                          std::to_string(input.points.size()) + " points within range: too few to register";
        return out;
    }
    if (!motion_.started) {
        restart(Eigen::Isometry3d::Identity(), map_points, at);
        out.pose = motion_.pose;
        return out;
    }
    const Eigen::Isometry3d prediction = motion_.predict(at);
    const double sigma = threshold_.sigma();
    const IcpSettings icp_settings{.max_distance = 3 * sigma, .kernel_scale = sigma / 3};
    IcpResult icp = register_scan(source, map_, prediction, icp_settings);
    // Deskewed again with the velocity of the step just registered (last pose to this one) instead of the
    // previous step's, and registered again from the result (it starts within millimetres: a 10x coarser
    // convergence test, the same result on KITTI for ~half the extra time).
    IcpSettings refine = icp_settings;
    refine.convergence *= 10;
    const auto tracked = [&] {
        return static_cast<double>(icp.inliers) >=
                   config_.min_inlier_ratio * static_cast<double>(source.size()) &&
               icp.pose.matrix().allFinite();
    };
    for (int pass = 0; pass < config_.deskew_passes && config_.deskew && filtered.has_times &&
                       at > motion_.stamp && tracked();
         ++pass) {
        // the same points, deskewed again from their raw coordinates
        map_points = deskewed(filtered, map_index,
                              se3_log(motion_.pose.inverse() * icp.pose) / (at - motion_.stamp), t_mid);
        source = gather(map_points, source_index);
        icp = register_scan(source, map_, icp.pose, refine);
    }
    if (!tracked()) {
        if (++lost_in_row_ >= config_.lost_before_restart) {
            restart(prediction, map_points, at);
            out.pose = motion_.pose;
            out.reinitialised = true;
            return out;
        }
        out.lost_reason = "only " + std::to_string(icp.inliers) + " of " + std::to_string(source.size()) +
                          " points match the map within " + std::to_string(3 * sigma) + " m";
        return out;
    }
    threshold_.add(prediction.inverse() * icp.pose, motion_.pose.inverse() * icp.pose);
    motion_.accept(icp.pose, at);
    lost_in_row_ = 0;
    map_.update(transformed(map_points, icp.pose), icp.pose.translation());
    out.pose = icp.pose * se3_exp(-t_mid * motion_.velocity);
    return out;
}

} // namespace slamfuse::algorithms::kiss
