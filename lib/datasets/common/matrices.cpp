#include "datasets/common/matrices.hpp"

namespace slamfuse::datasets {

Eigen::Isometry3d rigid_from_rows(const double* r, const Eigen::Vector3d& t) {
    Eigen::Matrix3d R;
    R << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::Quaterniond(R).normalized().toRotationMatrix();
    T.translation() = t;
    return T;
}

Eigen::Isometry3d from_rows_3x4(const double* m) {
    const double r[9] = {m[0], m[1], m[2], m[4], m[5], m[6], m[8], m[9], m[10]};
    return rigid_from_rows(r, Eigen::Vector3d(m[3], m[7], m[11]));
}

} // namespace slamfuse::datasets
