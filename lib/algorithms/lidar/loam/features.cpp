#include "algorithms/lidar/loam/features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <tbb/parallel_for.h>

namespace slamfuse::algorithms::loam {

std::vector<double> curvatures(const std::vector<Eigen::Vector3d>& points,
                               const std::vector<std::size_t>& line) {
    const std::size_t n = line.size();
    std::vector<double> c(n, std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = kNeighbours; i + kNeighbours < n; ++i) {
        const Eigen::Vector3d& p = points[line[i]];
        Eigen::Vector3d sum = -2.0 * kNeighbours * p;
        for (int j = 1; j <= kNeighbours; ++j)
            sum += points[line[i - j]] + points[line[i + j]];
        // Only across the chord from the 5th point before to the 5th after: uneven spacing along a straight
        // line (dropped points) is no curvature. Even spacing leaves the sum across it anyway.
        const Eigen::Vector3d chord = points[line[i + kNeighbours]] - points[line[i - kNeighbours]];
        if (chord.squaredNorm() > 0) sum -= sum.dot(chord) / chord.squaredNorm() * chord;
        c[i] = sum.norm() / (2.0 * kNeighbours * p.norm());
    }
    return c;
}

std::vector<bool> unreliable(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& line,
                             const FeatureConfig& config) {
    const std::size_t n = line.size();
    std::vector<bool> bad(n, false);
    auto mark = [&](std::size_t from, std::size_t to) { // [from, to), clamped
        for (std::size_t k = from; k < std::min(to, n); ++k)
            bad[k] = true;
    };
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Eigen::Vector3d &a = points[line[i]], &b = points[line[i + 1]];
        const double ra = a.norm(), rb = b.norm();
        if (std::abs(ra - rb) > config.occlusion_jump * std::min(ra, rb)) {
            // The farther side is occluded by the nearer one: its 5 points next to the step are unreliable.
            if (ra > rb)
                mark(i >= kNeighbours - 1 ? i + 1 - kNeighbours : 0, i + 1);
            else
                mark(i + 1, i + 1 + kNeighbours);
        }
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Eigen::Vector3d& p = points[line[i]];
        const double limit = config.parallel_ratio * p.norm();
        if ((points[line[i - 1]] - p).norm() > limit && (points[line[i + 1]] - p).norm() > limit)
            bad[i] = true;
    }
    return bad;
}

namespace {

/// Picks up to `count` points of the sector [begin, end) in the order of `order` (already sorted) for
/// which `accept(c)` holds, suppressing the neighbours of each pick.
template <class Accept>
void pick(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& line,
          const std::vector<double>& c, const std::vector<std::size_t>& order, std::vector<bool>& taken,
          int count, double gap, Accept accept, std::vector<Eigen::Vector3d>& out) {
    int picked = 0;
    for (std::size_t i : order) {
        if (picked >= count) break;
        if (taken[i] || !accept(c[i])) continue;
        out.push_back(points[line[i]]);
        ++picked;
        taken[i] = true;
        for (int side : {-1, 1})
            for (int l = 1; l <= kNeighbours; ++l) {
                const auto k = static_cast<std::ptrdiff_t>(i) + side * l;
                if (k < 0 || k >= static_cast<std::ptrdiff_t>(line.size())) break;
                const auto prev = static_cast<std::size_t>(k - side);
                if ((points[line[static_cast<std::size_t>(k)]] - points[line[prev]]).norm() > gap) break;
                taken[static_cast<std::size_t>(k)] = true;
            }
    }
}

/// The features of one ordered ring.
Features ring_features(const std::vector<Eigen::Vector3d>& points, const std::vector<std::size_t>& line,
                       const FeatureConfig& config) {
    Features out;
    if (line.size() < 2 * kNeighbours + 1) return out;
    const std::vector<double> c = curvatures(points, line);
    const std::vector<bool> bad = unreliable(points, line, config);
    std::vector<bool> taken = bad; // unreliable points are never chosen
    const std::size_t first = kNeighbours, last = line.size() - kNeighbours; // where c is defined
    const auto sectors = static_cast<std::size_t>(std::max(config.sectors, 1));
    for (std::size_t s = 0; s < sectors; ++s) {
        const std::size_t begin = first + (last - first) * s / sectors;
        const std::size_t end = first + (last - first) * (s + 1) / sectors;
        std::vector<std::size_t> order(end - begin);
        std::iota(order.begin(), order.end(), begin);
        std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return c[a] > c[b]; });
        pick(
            points, line, c, order, taken, config.edges_per_sector, config.suppress_gap,
            [&](double ci) { return ci > config.edge_threshold; }, out.edges);
        std::reverse(order.begin(), order.end());
        pick(
            points, line, c, order, taken, config.planes_per_sector, config.suppress_gap,
            [&](double ci) { return ci < config.plane_threshold; }, out.planes);
    }
    for (std::size_t i = first; i < last; ++i) // below plane_threshold, so never an edge
        if (!bad[i] && c[i] < config.plane_threshold) out.flat.push_back(points[line[i]]);
    return out;
}

} // namespace

Features extract_features(const std::vector<Eigen::Vector3d>& points,
                          const std::vector<std::vector<std::size_t>>& lines, const FeatureConfig& config) {
    // Rings are independent: each is processed in parallel, the results joined in ring order.
    std::vector<Features> per_ring(lines.size());
    tbb::parallel_for(std::size_t{0}, lines.size(),
                      [&](std::size_t r) { per_ring[r] = ring_features(points, lines[r], config); });
    Features out;
    for (const Features& f : per_ring) {
        out.edges.insert(out.edges.end(), f.edges.begin(), f.edges.end());
        out.planes.insert(out.planes.end(), f.planes.begin(), f.planes.end());
        out.flat.insert(out.flat.end(), f.flat.begin(), f.flat.end());
    }
    return out;
}

} // namespace slamfuse::algorithms::loam
