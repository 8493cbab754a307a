#include "algorithms/kiss/voxel_map.hpp"

#include <limits>

namespace slamfuse::algorithms::lidar {

void VoxelMap::update(const std::vector<Eigen::Vector3d>& world_points, const Eigen::Vector3d& origin) {
    for (const Eigen::Vector3d& p : world_points) {
        std::vector<Eigen::Vector3d>& cell = voxels_[voxel_of(p, voxel_size_)];
        if (cell.size() < max_points_) cell.push_back(p);
    }
    for (auto it = voxels_.begin(); it != voxels_.end();) {
        if ((it->second.front() - origin).norm() > max_range_)
            it = voxels_.erase(it);
        else
            ++it;
    }
}

std::optional<Eigen::Vector3d> VoxelMap::nearest(const Eigen::Vector3d& q) const {
    const Voxel c = voxel_of(q, voxel_size_);
    double best = std::numeric_limits<double>::infinity();
    std::optional<Eigen::Vector3d> found;
    for (int dx = -1; dx <= 1; ++dx)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dz = -1; dz <= 1; ++dz) {
                const auto it = voxels_.find(c + Voxel(dx, dy, dz));
                if (it == voxels_.end()) continue;
                for (const Eigen::Vector3d& p : it->second) {
                    const double d = (p - q).squaredNorm();
                    if (d < best) {
                        best = d;
                        found = p;
                    }
                }
            }
    return found;
}

std::size_t VoxelMap::size() const {
    std::size_t n = 0;
    for (const auto& [voxel, points] : voxels_)
        n += points.size();
    return n;
}

std::vector<Eigen::Vector3d> VoxelMap::points() const {
    std::vector<Eigen::Vector3d> out;
    out.reserve(size());
    for (const auto& [voxel, cell] : voxels_)
        out.insert(out.end(), cell.begin(), cell.end());
    return out;
}

} // namespace slamfuse::algorithms::lidar
