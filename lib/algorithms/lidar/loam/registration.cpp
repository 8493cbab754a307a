#include "algorithms/lidar/loam/registration.hpp"

#include "algorithms/lidar/loam/residuals.hpp"
#include "algorithms/lidar/normal_equations.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>

namespace slamfuse::algorithms::loam {

using geometry::se3_exp;
using geometry::Vector6d;
using lidar::NormalEquations;
namespace {

struct Linearised {
    NormalEquations edges, planes;
    Linearised& operator+=(const Linearised& o) {
        edges += o.edges, planes += o.planes;
        return *this;
    }
};

double huber_weight(double e, double delta) {
    return std::abs(e) <= delta ? 1.0 : delta / std::abs(e);
}

Linearised linearise(const Features& f, const FeatureMap& edge_map, const FeatureMap& plane_map,
                     const Eigen::Isometry3d& T, double distance, const RegistrationSettings& s) {
    const std::size_t n_edges = f.edges.size(), total = n_edges + f.planes.size();
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, total, 128), Linearised{},
        [&](const tbb::blocked_range<std::size_t>& range, Linearised acc) {
            std::vector<Eigen::Vector3d> near;
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                if (i < n_edges) {
                    const Eigen::Vector3d q = T * f.edges[i];
                    edge_map.nearest(q, s.neighbours, distance, near);
                    if (near.size() < s.neighbours) continue;
                    const std::optional<Line> line = fit_line(near, s.line_ratio);
                    if (!line) continue;
                    Eigen::Matrix<double, 3, 6> J;
                    const Eigen::Vector3d e = line_residual(*line, q, &J);
                    const double w = huber_weight(e.norm(), s.huber);
                    acc.edges.H.noalias() += w * J.transpose() * J;
                    acc.edges.b.noalias() += w * J.transpose() * e;
                    ++acc.edges.count;
                } else {
                    const Eigen::Vector3d q = T * f.planes[i - n_edges];
                    plane_map.nearest(q, s.neighbours, distance, near);
                    if (near.size() < s.neighbours) continue;
                    const std::optional<Plane> plane = fit_plane(near, s.plane_tolerance);
                    if (!plane) continue;
                    Eigen::Matrix<double, 1, 6> J;
                    const double e = plane_residual(*plane, q, &J);
                    const double w = huber_weight(e, s.huber);
                    acc.planes.H.noalias() += w * J.transpose() * J;
                    acc.planes.b.noalias() += w * e * J.transpose();
                    ++acc.planes.count;
                }
            }
            return acc;
        },
        [](Linearised a, const Linearised& b) { return a += b; });
}

} // namespace

RegistrationResult register_features(const Features& features, const FeatureMap& edges,
                                     const FeatureMap& planes, const Eigen::Isometry3d& initial,
                                     const RegistrationSettings& settings) {
    RegistrationResult result;
    result.pose = initial;
    double distance = std::max(settings.coarse_distance, settings.max_distance);
    for (result.iterations = 0; result.iterations < settings.max_iterations; ++result.iterations) {
        const Linearised lin = linearise(features, edges, planes, result.pose, distance, settings);
        distance = std::max(distance / 2, settings.max_distance);
        result.edge_matches = lin.edges.count;
        result.plane_matches = lin.planes.count;
        NormalEquations eq = lin.edges;
        eq += lin.planes;
        if (eq.count < 6) return result;
        const Vector6d dx = eq.H.ldlt().solve(-eq.b);
        if (!dx.allFinite()) return result;
        result.pose = se3_exp(dx) * result.pose;
        if (dx.norm() < settings.convergence) {
            result.converged = true;
            break;
        }
    }
    return result;
}

} // namespace slamfuse::algorithms::loam
