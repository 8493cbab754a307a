#pragma once
// Scan preprocessing shared by the LiDAR methods: range filter, motion compensation, voxel subsampling.
#include "algorithms/lidar/frame.hpp"
#include "algorithms/kiss/se3.hpp"

#include <vector>

namespace slamfuse::algorithms::lidar {

/// Integer voxel coordinates floor(p / size), and their hash (three large primes, xor).
using Voxel = Eigen::Vector3i;
inline Voxel voxel_of(const Eigen::Vector3d& p, double size) {
    return (p / size).array().floor().cast<int>();
}
struct VoxelHash {
    std::size_t operator()(const Voxel& v) const {
        return static_cast<std::size_t>(v.x()) * 73856093u ^ static_cast<std::size_t>(v.y()) * 19349669u ^
               static_cast<std::size_t>(v.z()) * 83492791u;
    }
};

/// Keeps the points with min_range < |p| < max_range (times and rings follow their points).
Scan range_filter(const Scan& scan, double min_range, double max_range);

/// Motion compensation with a constant velocity `twist_per_s` (the sensor's motion in its own frame, per
/// second): a point measured at time t from the stamp is moved to the sensor frame at time `reference`,
/// p' = exp((t - reference) xi) p. The scan's points as measured when it has no times.
std::vector<Eigen::Vector3d> deskewed(const Scan& scan, const Vector6d& twist_per_s, double reference);
/// The same for the points at `indices` only.
std::vector<Eigen::Vector3d> deskewed(const Scan& scan, const std::vector<std::size_t>& indices,
                                      const Vector6d& twist_per_s, double reference);

/// The middle of the scan's point times, (min + max) / 2 (0 without times): deskewing to it halves the
/// largest extrapolation of the velocity, and so the distortion a velocity error leaves.
double mid_time(const Scan& scan);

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
