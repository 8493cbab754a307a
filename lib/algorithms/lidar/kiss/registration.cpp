#include "algorithms/lidar/kiss/registration.hpp"

#include "algorithms/lidar/normal_equations.hpp"
#include "algorithms/lidar/preprocess.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

namespace slamfuse::algorithms::kiss {

using geometry::se3_exp;
using geometry::skew;
using geometry::Vector6d;
using lidar::NormalEquations;
using lidar::transformed;
using lidar::VoxelMap;
namespace {

NormalEquations linearise(const std::vector<Eigen::Vector3d>& points, const VoxelMap& map,
                          const IcpSettings& s) {
    const double max_sq = s.max_distance * s.max_distance, k = s.kernel_scale;
    return tbb::parallel_reduce(
        tbb::blocked_range<std::size_t>(0, points.size(), 256), NormalEquations{},
        [&](const tbb::blocked_range<std::size_t>& range, NormalEquations acc) {
            for (std::size_t i = range.begin(); i != range.end(); ++i) {
                const Eigen::Vector3d& p = points[i];
                const std::optional<VoxelMap::Match> q = map.nearest(p);
                if (!q) continue;
                const Eigen::Vector3d r = p - q->point;
                const double r2 = r.squaredNorm();
                if (r2 > max_sq) continue;
                Eigen::Matrix<double, 3, 6> J;
                J.leftCols<3>().setIdentity();
                J.rightCols<3>() = -geometry::skew(p);
                if (s.planar && q->normal) {
                    // Along the plane's normal only: e = n . r, de/dx = n^T J.
                    const Eigen::Vector3d& n = *q->normal;
                    const double e = n.dot(r);
                    const Vector6d Jn = J.transpose() * n;
                    const double w = k * k / ((k + e * e) * (k + e * e));
                    acc.H.noalias() += w * Jn * Jn.transpose();
                    acc.b.noalias() += w * e * Jn;
                } else {
                    const double w = k * k / ((k + r2) * (k + r2));
                    acc.H.noalias() += J.transpose() * w * J;
                    acc.b.noalias() += J.transpose() * w * r;
                }
                ++acc.count;
            }
            return acc;
        },
        [](NormalEquations a, const NormalEquations& b) { return a += b; });
}

} // namespace

IcpResult register_scan(const std::vector<Eigen::Vector3d>& source, const VoxelMap& map,
                        const Eigen::Isometry3d& initial, const IcpSettings& settings) {
    IcpResult result;
    result.pose = initial;
    std::vector<Eigen::Vector3d> points = transformed(source, initial);
    for (result.iterations = 0; result.iterations < settings.max_iterations; ++result.iterations) {
        const NormalEquations eq = linearise(points, map, settings);
        result.inliers = eq.count;
        if (eq.count < 6) return result;
        const Vector6d dx = eq.H.ldlt().solve(-eq.b);
        if (!dx.allFinite()) return result;
        const Eigen::Isometry3d step = se3_exp(dx);
        tbb::parallel_for(tbb::blocked_range<std::size_t>(0, points.size(), 1024),
                          [&](const tbb::blocked_range<std::size_t>& range) {
                              for (std::size_t i = range.begin(); i != range.end(); ++i)
                                  points[i] = step * points[i];
                          });
        result.pose = step * result.pose;
        if (dx.norm() < settings.convergence) {
            result.converged = true;
            break;
        }
    }
    return result;
}

} // namespace slamfuse::algorithms::kiss
