#include "algorithms/lidar/loam/residuals.hpp"

#include "algorithms/lidar/spread.hpp"

namespace slamfuse::algorithms::loam {

using geometry::skew;
using lidar::Spread;
using lidar::spread_of;
namespace {

std::optional<Spread> spread(const std::vector<Eigen::Vector3d>& points) {
    if (points.size() < 3) return std::nullopt;
    return spread_of(points);
}

Eigen::Matrix<double, 3, 6> point_jacobian(const Eigen::Vector3d& q) {
    Eigen::Matrix<double, 3, 6> J;
    J.leftCols<3>().setIdentity();
    J.rightCols<3>() = -geometry::skew(q);
    return J;
}

} // namespace

std::optional<Line> fit_line(const std::vector<Eigen::Vector3d>& points, double line_ratio) {
    const std::optional<Spread> s = spread(points);
    if (!s) return std::nullopt;
    const Eigen::Vector3d l = s->eig.eigenvalues();
    if (!(l(2) > line_ratio * l(1)) || !(l(2) > 0)) return std::nullopt;
    return Line{s->mean, s->eig.eigenvectors().col(2).normalized()};
}

std::optional<Plane> fit_plane(const std::vector<Eigen::Vector3d>& points, double plane_tolerance) {
    const std::optional<Spread> s = spread(points);
    if (!s || !(s->eig.eigenvalues()(1) > 0)) return std::nullopt; // collinear points span no plane
    const Eigen::Vector3d n = s->eig.eigenvectors().col(0).normalized();
    const Plane plane{n, -n.dot(s->mean)};
    for (const Eigen::Vector3d& p : points)
        if (std::abs(n.dot(p) + plane.d) > plane_tolerance) return std::nullopt;
    return plane;
}

Eigen::Vector3d line_residual(const Line& line, const Eigen::Vector3d& q, Eigen::Matrix<double, 3, 6>* J) {
    const Eigen::Matrix3d across = Eigen::Matrix3d::Identity() - line.direction * line.direction.transpose();
    if (J) *J = across * point_jacobian(q);
    return across * (q - line.point);
}

double plane_residual(const Plane& plane, const Eigen::Vector3d& q, Eigen::Matrix<double, 1, 6>* J) {
    if (J) *J = plane.normal.transpose() * point_jacobian(q);
    return plane.normal.dot(q) + plane.d;
}

} // namespace slamfuse::algorithms::loam
