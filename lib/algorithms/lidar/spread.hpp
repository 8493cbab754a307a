#pragma once
// The spread of a few points: their mean and the eigen decomposition of their covariance
// C = 1/n sum (p - mean)(p - mean)^T (eigenvalues ascending). kiss fits voxel planes with it, loam its
// neighbours' lines and planes.
#include <Eigen/Eigenvalues>

#include <vector>

namespace slamfuse::algorithms::lidar {

struct Spread {
    Eigen::Vector3d mean;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
};

/// Needs at least one point.
inline Spread spread_of(const std::vector<Eigen::Vector3d>& points) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : points)
        mean += p;
    mean /= static_cast<double>(points.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points)
        cov.noalias() += (p - mean) * (p - mean).transpose();
    cov /= static_cast<double>(points.size());
    return {mean, Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov)};
}

} // namespace slamfuse::algorithms::lidar
