#pragma once
// Scan preprocessing shared by the LiDAR methods: range filter, voxel subsampling, point-set helpers.
#include "algorithms/lidar/frame.hpp"
#include "algorithms/lidar/voxel.hpp"

#include <vector>

namespace slamfuse::algorithms::lidar {

/// Keeps the points with min_range < |p| < max_range (times and rings follow their points).
Scan range_filter(const Scan& scan, double min_range, double max_range);

/// One point per voxel of the given size: the first one met, an original measurement (not a centroid).
std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points, double voxel_size);
/// The same selection as indices into `points`.
std::vector<std::size_t> voxel_downsample_indices(const std::vector<Eigen::Vector3d>& points,
                                                  double voxel_size);

/// points[i] for each i of `indices`.
std::vector<Eigen::Vector3d> gather(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::size_t>& indices);

std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& points,
                                         const Eigen::Isometry3d& T);

} // namespace slamfuse::algorithms::lidar
