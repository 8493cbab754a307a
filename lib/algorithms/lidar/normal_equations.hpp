#pragma once
// Gauss-Newton normal equations of an SE(3) registration, summed over residuals (in parallel, then
// added): H = sum_i J_i^T w_i J_i, b = sum_i J_i^T w_i e_i, and the number of residuals; the step solves
// H dx = -b. Shared by kiss's ICP and loam's feature registration.
#include "geometry/lie.hpp"

#include <cstddef>

namespace slamfuse::algorithms::lidar {

using geometry::Vector6d;

struct NormalEquations {
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    Vector6d b = Vector6d::Zero();
    std::size_t count = 0;
    NormalEquations& operator+=(const NormalEquations& o) {
        H += o.H, b += o.b, count += o.count;
        return *this;
    }
};

} // namespace slamfuse::algorithms::lidar
