#pragma once
// KISS-ICP's map: a hash of voxels (edge = voxel_size), each holding at most `max_points` points in world
// coordinates; voxels farther than max_range from the sensor are dropped after each update.
// Each voxel also keeps a normal when the points of it and its 6 face neighbours lie on a plane (at least 5
// points, covariance eigenvalues l0 <= l1 <= l2 with l0 < 0.01 l1 and sqrt(l0) < voxel_size / 20): the
// registration measures matches in such voxels along the normal only (docs/algorithms-lidar.md, "flat
// ground").
#include "algorithms/lidar/voxel.hpp"

#include <Eigen/Geometry>

#include <optional>
#include <unordered_map>
#include <vector>

namespace slamfuse::algorithms::lidar {

class VoxelMap {
  public:
    VoxelMap(double voxel_size, double max_range, std::size_t max_points)
        : voxel_size_(voxel_size), max_range_(max_range), max_points_(max_points) {}

    /// Adds world points (a full voxel takes no more) and removes voxels out of range of `origin`.
    void update(const std::vector<Eigen::Vector3d>& world_points, const Eigen::Vector3d& origin);
    struct Match {
        Eigen::Vector3d point;
        std::optional<Eigen::Vector3d> normal; // of the match's voxel, when its points are planar
    };
    /// The nearest map point in the 8 voxels nearest q (all within voxel_size / 2 of it), or nothing.
    std::optional<Match> nearest(const Eigen::Vector3d& q) const;

    bool empty() const { return voxels_.empty(); }
    void clear() { voxels_.clear(); }
    std::size_t size() const;
    /// Every stored point.
    std::vector<Eigen::Vector3d> points() const;

  private:
    double voxel_size_, max_range_;
    std::size_t max_points_;
    struct Cell {
        std::vector<Eigen::Vector3d> points;
        std::optional<Eigen::Vector3d> normal;
    };
    std::unordered_map<Voxel, Cell, VoxelHash> voxels_;
};

} // namespace slamfuse::algorithms::lidar
