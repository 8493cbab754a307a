#pragma once
// Integer voxel coordinates floor(p / size), and their hash (three large primes, xor).
#include <Eigen/Core>

#include <cstddef>

namespace slamfuse::algorithms::lidar {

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

} // namespace slamfuse::algorithms::lidar
