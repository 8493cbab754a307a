#pragma once
// loam's two residuals, on a world point q = T p (p in the sensor frame), with the Jacobian of a left
// perturbation T <- exp(dx) T, dx = (v, w): dq/dx = [I, -[q]x].
//  - point to line: the line through c with unit direction u (fitted to the nearest map edge points),
//    e = (I - u u^T)(q - c), the component of q - c across the line; J = (I - u u^T) [I, -[q]x].
//  - point to plane: the plane n . x + d = 0 (unit n, fitted to the nearest map planar points),
//    e = n . q + d; J = n^T [I, -[q]x].
// Fits from the covariance of the neighbours (eigenvalues l0 <= l1 <= l2): a line when l2 > line_ratio l1
// (u the eigenvector of l2); a plane when every neighbour is within plane_tolerance of it (n the
// eigenvector of l0, the least-squares plane through the centroid).
#include "geometry/lie.hpp"

#include <optional>
#include <vector>

namespace slamfuse::algorithms::loam {

struct Line {
    Eigen::Vector3d point, direction;
};
struct Plane {
    Eigen::Vector3d normal;
    double d = 0;
};

std::optional<Line> fit_line(const std::vector<Eigen::Vector3d>& points, double line_ratio);
std::optional<Plane> fit_plane(const std::vector<Eigen::Vector3d>& points, double plane_tolerance);

Eigen::Vector3d line_residual(const Line& line, const Eigen::Vector3d& q, Eigen::Matrix<double, 3, 6>* J);
double plane_residual(const Plane& plane, const Eigen::Vector3d& q, Eigen::Matrix<double, 1, 6>* J);

} // namespace slamfuse::algorithms::loam
