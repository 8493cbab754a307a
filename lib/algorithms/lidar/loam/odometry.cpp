#include "algorithms/lidar/loam/odometry.hpp"

#include "algorithms/lidar/deskew.hpp"
#include "algorithms/lidar/preprocess.hpp"

#include <string>

namespace slamfuse::algorithms::loam {

using geometry::se3_exp;
using geometry::se3_log;
using geometry::Vector6d;
using lidar::deskewed;
using lidar::mid_time;
using lidar::range_filter;
using lidar::Scan;
using lidar::Tracked;
using lidar::transformed;
using lidar::voxel_downsample;

LoamOdometry::LoamOdometry(LoamConfig config)
    : config_(config), edge_map_(config.edge_voxel, config.map_cell, config.max_range),
      plane_map_(config.plane_voxel, config.map_cell, config.max_range) {}

void LoamOdometry::add_to_map(const Features& features, const Eigen::Isometry3d& pose) {
    edge_map_.update(transformed(features.edges, pose), pose.translation());
    plane_map_.update(transformed(features.flat, pose), pose.translation());
}

void LoamOdometry::restart(const Eigen::Isometry3d& pose, const Features& features, double stamp) {
    edge_map_.clear();
    plane_map_.clear();
    motion_.reset(pose, stamp);
    has_velocity_ = false;
    lost_in_row_ = 0;
    add_to_map(features, pose);
}

Tracked LoamOdometry::track(const Scan& input) {
    const Scan filtered = range_filter(input, config_.min_range, config_.max_range);
    // Deskewed to the middle of the sweep, registered there, answered at the stamp (T_mid exp(-t_mid xi)).
    const double t_mid = config_.deskew ? mid_time(filtered) : 0;
    const double at = filtered.stamp_s + t_mid;
    const std::vector<std::uint16_t> rings = assign_rings(filtered, config_.rings);
    const auto features_of = [&](const Vector6d& velocity) {
        const std::vector<Eigen::Vector3d> points =
            config_.deskew ? deskewed(filtered, velocity, t_mid) : filtered.points;
        Features f = extract_features(points, ring_lines(points, rings), config_.features);
        f.edges = voxel_downsample(f.edges, config_.edge_voxel);
        f.planes = voxel_downsample(f.planes, config_.plane_voxel);
        f.flat = voxel_downsample(f.flat, config_.plane_voxel);
        return f;
    };
    Features features = features_of(motion_.velocity);

    Tracked out;
    if (features.edges.size() < config_.min_edges || features.planes.size() < config_.min_planes) {
        ++lost_in_row_;
        out.lost_reason = std::to_string(features.edges.size()) + " edge and " +
                          std::to_string(features.planes.size()) + " planar features from " +
                          std::to_string(filtered.points.size()) + " of " +
                          std::to_string(input.points.size()) + " points within range: too few to register";
        return out;
    }
    if (!motion_.started) {
        restart(Eigen::Isometry3d::Identity(), features, at);
        out.pose = motion_.pose;
        return out;
    }
    const Eigen::Isometry3d prediction = motion_.predict(at);
    // Only the first scan after a (re)start, predicted at rest, needs the wide first search.
    RegistrationSettings settings = config_.registration;
    if (has_velocity_) settings.coarse_distance = settings.max_distance;
    RegistrationResult reg = register_features(features, edge_map_, plane_map_, prediction, settings);
    std::size_t total = 0, matched = 0;
    const auto tracked = [&] {
        total = features.edges.size() + features.planes.size();
        matched = reg.edge_matches + reg.plane_matches;
        return static_cast<double>(matched) >= config_.min_match_ratio * static_cast<double>(total) &&
               reg.pose.matrix().allFinite();
    };
    // A sparse map (a thinned or sparse scan) may hold fewer than `neighbours` points within max_distance
    // of most features: a scan that matches too few is registered again from the prediction with the
    // neighbour search widened to sparse_distance (a dense map never gets here, so it is unchanged).
    if (!tracked() && config_.sparse_distance > settings.max_distance) {
        settings.max_distance = config_.sparse_distance;
        settings.coarse_distance = std::max(settings.coarse_distance, settings.max_distance);
        reg = register_features(features, edge_map_, plane_map_, prediction, settings);
    }
    // Deskewed again with the velocity of the step just registered (last pose to this one) instead of the
    // previous step's; the features are extracted again and registered from the result.
    for (int pass = 0; pass < config_.deskew_passes && config_.deskew && filtered.has_times &&
                       at > motion_.stamp && tracked();
         ++pass) {
        features = features_of(se3_log(motion_.pose.inverse() * reg.pose) / (at - motion_.stamp));
        settings.coarse_distance = settings.max_distance;
        reg = register_features(features, edge_map_, plane_map_, reg.pose, settings);
    }
    if (!tracked()) {
        if (++lost_in_row_ >= config_.lost_before_restart) {
            restart(prediction, features, at);
            out.pose = motion_.pose;
            out.reinitialised = true;
            return out;
        }
        out.lost_reason = "only " + std::to_string(matched) + " of " + std::to_string(total) +
                          " features match a line or plane of the map";
        return out;
    }
    motion_.accept(reg.pose, at);
    has_velocity_ = true;
    lost_in_row_ = 0;
    add_to_map(features, reg.pose);
    out.pose = reg.pose * se3_exp(-t_mid * motion_.velocity);
    return out;
}

} // namespace slamfuse::algorithms::loam
