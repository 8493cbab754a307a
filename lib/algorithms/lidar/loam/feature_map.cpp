#include "algorithms/lidar/loam/feature_map.hpp"

#include <algorithm>
#include <cmath>

namespace slamfuse::algorithms::loam {

using lidar::Voxel;
using lidar::voxel_of;

void FeatureMap::update(const std::vector<Eigen::Vector3d>& world_points, const Eigen::Vector3d& origin) {
    for (const Eigen::Vector3d& p : world_points)
        if (filled_.insert(voxel_of(p, filter_size_)).second) cells_[voxel_of(p, cell_size_)].push_back(p);
    const double r2 = radius_ * radius_;
    for (auto it = cells_.begin(); it != cells_.end();) {
        const Eigen::Vector3d centre = (it->first.cast<double>().array() + 0.5).matrix() * cell_size_;
        if ((centre - origin).squaredNorm() > r2) {
            for (const Eigen::Vector3d& p : it->second)
                filled_.erase(voxel_of(p, filter_size_));
            it = cells_.erase(it);
        } else {
            ++it;
        }
    }
}

void FeatureMap::nearest(const Eigen::Vector3d& q, std::size_t k, double distance,
                         std::vector<Eigen::Vector3d>& out) const {
    const Voxel low = voxel_of(q - Eigen::Vector3d::Constant(distance), cell_size_);
    const Voxel high = voxel_of(q + Eigen::Vector3d::Constant(distance), cell_size_);
    thread_local std::vector<std::pair<double, const Eigen::Vector3d*>> found; // one per worker thread
    found.clear();
    const double max_sq = distance * distance;
    for (int x = low.x(); x <= high.x(); ++x)
        for (int y = low.y(); y <= high.y(); ++y)
            for (int z = low.z(); z <= high.z(); ++z) {
                const auto it = cells_.find(Voxel(x, y, z));
                if (it == cells_.end()) continue;
                for (const Eigen::Vector3d& p : it->second) {
                    const double d2 = (p - q).squaredNorm();
                    if (d2 <= max_sq) found.emplace_back(d2, &p);
                }
            }
    const std::size_t n = std::min(k, found.size());
    std::partial_sort(found.begin(), found.begin() + static_cast<std::ptrdiff_t>(n), found.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
    out.clear();
    for (std::size_t i = 0; i < n; ++i)
        out.push_back(*found[i].second);
}

void FeatureMap::clear() {
    cells_.clear();
    filled_.clear();
}

} // namespace slamfuse::algorithms::loam
