#include "algorithms/lidar/voxel_map.hpp"

#include "algorithms/lidar/spread.hpp"

#include <limits>
#include <unordered_set>

namespace slamfuse::algorithms::lidar {
namespace {

// The voxel itself and its 6 face neighbours.
const Voxel kFace[7] = {{0, 0, 0}, {1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

std::optional<Eigen::Vector3d> plane_normal(const std::vector<Eigen::Vector3d>& points, double voxel_size) {
    if (points.size() < 5) return std::nullopt;
    const Spread s = spread_of(points);
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& eig = s.eig;
    const Eigen::Vector3d l = eig.eigenvalues(); // ascending
    const double thickness = voxel_size / 20;
    if (l[0] < 0.01 * l[1] && l[0] < thickness * thickness) return Eigen::Vector3d(eig.eigenvectors().col(0));
    return std::nullopt;
}

} // namespace

void VoxelMap::update(const std::vector<Eigen::Vector3d>& world_points, const Eigen::Vector3d& origin) {
    std::unordered_set<Voxel, VoxelHash> grown;
    for (const Eigen::Vector3d& p : world_points) {
        const Voxel v = voxel_of(p, voxel_size_);
        Cell& cell = voxels_[v];
        if (cell.points.size() < max_points_) cell.points.push_back(p), grown.insert(v);
    }
    // A voxel's plane is fitted to its points and those of its 6 face neighbours: a young map (one scan)
    // holds too few points a voxel for a plane of its own.
    std::unordered_set<Voxel, VoxelHash> refit;
    for (const Voxel& v : grown)
        for (const Voxel& d : kFace)
            refit.insert(v + d);
    std::vector<Eigen::Vector3d> around;
    for (const Voxel& v : refit) {
        const auto it = voxels_.find(v);
        if (it == voxels_.end()) continue;
        around.clear();
        for (const Voxel& d : kFace)
            if (const auto n = voxels_.find(v + d); n != voxels_.end())
                around.insert(around.end(), n->second.points.begin(), n->second.points.end());
        it->second.normal = plane_normal(around, voxel_size_);
    }
    for (auto it = voxels_.begin(); it != voxels_.end();) {
        if ((it->second.points.front() - origin).norm() > max_range_)
            it = voxels_.erase(it);
        else
            ++it;
    }
}

std::optional<VoxelMap::Match> VoxelMap::nearest(const Eigen::Vector3d& q) const {
    // The 2 x 2 x 2 voxels nearest q: its own and, on each axis, the neighbour on the side of q's half of
    // its voxel; every point within voxel_size / 2 of q is in them.
    const Eigen::Vector3d scaled = q / voxel_size_;
    const Voxel c = scaled.array().floor().cast<int>();
    Voxel side;
    for (int a = 0; a < 3; ++a)
        side[a] = scaled[a] - c[a] < 0.5 ? -1 : 1;
    double best = std::numeric_limits<double>::infinity();
    std::optional<Match> found;
    for (int corner = 0; corner < 8; ++corner) {
        const Voxel v =
            c + Voxel(corner & 1 ? side.x() : 0, corner & 2 ? side.y() : 0, corner & 4 ? side.z() : 0);
        const auto it = voxels_.find(v);
        if (it == voxels_.end()) continue;
        for (const Eigen::Vector3d& p : it->second.points) {
            const double d = (p - q).squaredNorm();
            if (d < best) {
                best = d;
                found = Match{p, it->second.normal};
            }
        }
    }
    return found;
}

std::size_t VoxelMap::size() const {
    std::size_t n = 0;
    for (const auto& [voxel, cell] : voxels_)
        n += cell.points.size();
    return n;
}

std::vector<Eigen::Vector3d> VoxelMap::points() const {
    std::vector<Eigen::Vector3d> out;
    out.reserve(size());
    for (const auto& [voxel, cell] : voxels_)
        out.insert(out.end(), cell.points.begin(), cell.points.end());
    return out;
}

} // namespace slamfuse::algorithms::lidar
