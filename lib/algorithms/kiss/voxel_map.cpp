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
    // The 2 x 2 x 2 voxels nearest q: its own and, on each axis, the neighbour on the side of q's half of
    // its voxel; every point within voxel_size / 2 of q is in them.
    const Eigen::Vector3d scaled = q / voxel_size_;
    const Voxel c = scaled.array().floor().cast<int>();
    Voxel side;
    for (int a = 0; a < 3; ++a)
        side[a] = scaled[a] - c[a] < 0.5 ? -1 : 1;
    double best = std::numeric_limits<double>::infinity();
    std::optional<Eigen::Vector3d> found;
    for (int corner = 0; corner < 8; ++corner) {
        const Voxel v =
            c + Voxel(corner & 1 ? side.x() : 0, corner & 2 ? side.y() : 0, corner & 4 ? side.z() : 0);
        const auto it = voxels_.find(v);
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
