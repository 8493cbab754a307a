#include "algorithms/lidar/preprocess.hpp"

#include <algorithm>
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

namespace {
Eigen::Vector3d deskewed_point(const Scan& scan, std::size_t i, const Vector6d& twist_per_s,
                               double reference) {
    return se3_exp((scan.times[i] - reference) * twist_per_s) * scan.points[i];
}
} // namespace

std::vector<Eigen::Vector3d> deskewed(const Scan& scan, const Vector6d& twist_per_s, double reference) {
    if (!scan.has_times) return scan.points;
    std::vector<Eigen::Vector3d> out(scan.points.size());
    for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = deskewed_point(scan, i, twist_per_s, reference);
    return out;
}

std::vector<Eigen::Vector3d> deskewed(const Scan& scan, const std::vector<std::size_t>& indices,
                                      const Vector6d& twist_per_s, double reference) {
    std::vector<Eigen::Vector3d> out;
    out.reserve(indices.size());
    for (const std::size_t i : indices)
        out.push_back(scan.has_times ? deskewed_point(scan, i, twist_per_s, reference) : scan.points[i]);
    return out;
}

double mid_time(const Scan& scan) {
    if (!scan.has_times || scan.times.empty()) return 0;
    const auto [lo, hi] = std::minmax_element(scan.times.begin(), scan.times.end());
    return (*lo + *hi) / 2;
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
