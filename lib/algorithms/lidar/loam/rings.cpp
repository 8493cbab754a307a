#include "algorithms/lidar/loam/rings.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace slamfuse::algorithms::loam {
namespace {

double elevation_deg(const Eigen::Vector3d& p) {
    return std::atan2(p.z(), p.head<2>().norm()) * 180 / M_PI;
}

std::vector<std::uint16_t> rings_by_fov(const std::vector<Eigen::Vector3d>& points, const RingSpec& spec) {
    const double span = spec.fov_up_deg - spec.fov_down_deg;
    const double top = static_cast<double>(spec.beams - 1);
    std::vector<std::uint16_t> rings(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double k = std::round((elevation_deg(points[i]) - spec.fov_down_deg) / span * top);
        rings[i] = static_cast<std::uint16_t>(std::clamp(k, 0.0, top));
    }
    return rings;
}

std::vector<std::uint16_t> rings_by_clustering(const std::vector<Eigen::Vector3d>& points, double gap_deg) {
    std::vector<double> e(points.size());
    for (std::size_t i = 0; i < points.size(); ++i)
        e[i] = elevation_deg(points[i]);
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return e[a] < e[b]; });
    std::vector<std::uint16_t> rings(points.size());
    std::uint16_t ring = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
        if (k > 0 && e[order[k]] - e[order[k - 1]] > gap_deg && ring < UINT16_MAX) ++ring;
        rings[order[k]] = ring;
    }
    return rings;
}

} // namespace

std::vector<std::uint16_t> assign_rings(const lidar::Scan& scan, const RingSpec& spec) {
    const bool has_field =
        std::any_of(scan.rings.begin(), scan.rings.end(), [](std::uint16_t r) { return r > 0; });
    if (spec.use_field && has_field && scan.rings.size() == scan.points.size()) return scan.rings;
    if (spec.beams > 1 && spec.fov_up_deg > spec.fov_down_deg) return rings_by_fov(scan.points, spec);
    return rings_by_clustering(scan.points, spec.gap_deg);
}

std::vector<std::vector<std::size_t>> ring_lines(const std::vector<Eigen::Vector3d>& points,
                                                 const std::vector<std::uint16_t>& rings) {
    std::map<std::uint16_t, std::vector<std::size_t>> by_ring;
    for (std::size_t i = 0; i < points.size(); ++i)
        by_ring[rings[i]].push_back(i);
    std::vector<std::vector<std::size_t>> lines;
    lines.reserve(by_ring.size());
    for (auto& [ring, indices] : by_ring) {
        std::vector<double> azimuth(indices.size());
        for (std::size_t k = 0; k < indices.size(); ++k)
            azimuth[k] = std::atan2(points[indices[k]].y(), points[indices[k]].x());
        std::vector<std::size_t> order(indices.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return azimuth[a] < azimuth[b]; });
        std::vector<std::size_t> line(indices.size());
        for (std::size_t k = 0; k < order.size(); ++k)
            line[k] = indices[order[k]];
        lines.push_back(std::move(line));
    }
    return lines;
}

} // namespace slamfuse::algorithms::loam
