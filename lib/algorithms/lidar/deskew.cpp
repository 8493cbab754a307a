#include "algorithms/lidar/deskew.hpp"

#include <algorithm>

namespace slamfuse::algorithms::lidar {

using geometry::se3_exp;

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

} // namespace slamfuse::algorithms::lidar
