#pragma once
// loam's local map of one feature kind (edges or planes), in world coordinates: voxel-filtered (one point,
// the first to arrive, per voxel of `filter_size`), kept within `radius` of the sensor, and searched for the
// k nearest points of a query within a given distance. The points live in a hash of cells of edge
// `cell_size`; a search visits the cells overlapping the cube around the query (at most 8 while the distance
// is at most half a cell).
#include "algorithms/lidar/voxel.hpp"

#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace slamfuse::algorithms::loam {

class FeatureMap {
  public:
    FeatureMap(double filter_size, double cell_size, double radius)
        : filter_size_(filter_size), cell_size_(cell_size), radius_(radius) {}

    /// Adds world points (one per filter voxel) and drops cells whose centre is beyond `radius` of `origin`.
    void update(const std::vector<Eigen::Vector3d>& world_points, const Eigen::Vector3d& origin);
    /// The k nearest map points of q within `distance`, nearest first (fewer when the map has fewer), into
    /// `out` (reused by the caller: this runs once per feature and iteration).
    void nearest(const Eigen::Vector3d& q, std::size_t k, double distance,
                 std::vector<Eigen::Vector3d>& out) const;

    std::size_t size() const { return filled_.size(); }
    bool empty() const { return filled_.empty(); }
    void clear();

  private:
    double filter_size_, cell_size_, radius_;
    std::unordered_map<lidar::Voxel, std::vector<Eigen::Vector3d>, lidar::VoxelHash> cells_;
    std::unordered_set<lidar::Voxel, lidar::VoxelHash> filled_; // filter voxels holding a point
};

} // namespace slamfuse::algorithms::loam
