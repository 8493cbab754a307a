#include "algorithms/lidar/preprocess.hpp"

#include <unordered_set>

namespace slamfuse::algorithms::lidar {

Scan range_filter(const Scan& scan, double min_range, double max_range) {
    Scan out;
    out.stamp_s = scan.stamp_s;
    out.has_times = scan.has_times;
    for (std::size_t i = 0; i < scan.points.size(); ++i) {
        const double r = scan.points[i].norm();
        if (r <= min_range || r >= max_range) continue;
        out.points.push_back(scan.points[i]);
        out.times.push_back(scan.times[i]);
        out.rings.push_back(scan.rings[i]);
    }
    return out;
}

std::vector<std::size_t> voxel_downsample_indices(const std::vector<Eigen::Vector3d>& points,
                                                  double voxel_size) {
    std::unordered_set<Voxel, VoxelHash> seen;
    seen.reserve(points.size());
    std::vector<std::size_t> out;
    out.reserve(points.size() / 4);
    for (std::size_t i = 0; i < points.size(); ++i)
        if (seen.insert(voxel_of(points[i], voxel_size)).second) out.push_back(i);
    return out;
}

std::vector<Eigen::Vector3d> voxel_downsample(const std::vector<Eigen::Vector3d>& points, double voxel_size) {
    return gather(points, voxel_downsample_indices(points, voxel_size));
}

std::vector<Eigen::Vector3d> gather(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::size_t>& indices) {
    std::vector<Eigen::Vector3d> out;
    out.reserve(indices.size());
    for (const std::size_t i : indices)
        out.push_back(points[i]);
    return out;
}

std::vector<Eigen::Vector3d> transformed(const std::vector<Eigen::Vector3d>& points,
                                         const Eigen::Isometry3d& T) {
    std::vector<Eigen::Vector3d> out;
    out.reserve(points.size());
    for (const Eigen::Vector3d& p : points)
        out.push_back(T * p);
    return out;
}

} // namespace slamfuse::algorithms::lidar
