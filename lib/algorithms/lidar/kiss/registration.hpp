#pragma once
// Point-to-point ICP against the voxel map, solved by Gauss-Newton on SE(3) with a Geman-McClure kernel.
// Each iteration pairs every (transformed) source point p with its nearest map point q within
// max_distance, residual r = p - q, Jacobian of a left perturbation exp(dx) T: J = [I, -[p]x]; the
// Geman-McClure weight w = k^2 / (k + |r|^2)^2 (k = kernel scale) down-weights large residuals. The normal
// equations sum_i J^T w J dx = -sum_i J^T w r are accumulated in parallel over points (TBB).
#include "algorithms/lidar/voxel_map.hpp"

namespace slamfuse::algorithms::kiss {

struct IcpSettings {
    double max_distance = 6.0;
    double kernel_scale = 0.66;
    int max_iterations = 500;
    double convergence = 1e-4; // |dx| that ends the iterations
    bool planar = true;        // a match in a planar voxel counts along its normal only (e = n . r)
};

struct IcpResult {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); // T_world_sensor
    std::size_t inliers = 0;                                // correspondences in the last iteration
    int iterations = 0;
    bool converged = false;
};

/// Registers `source` (sensor frame) to the map starting from `initial`.
IcpResult register_scan(const std::vector<Eigen::Vector3d>& source, const lidar::VoxelMap& map,
                        const Eigen::Isometry3d& initial, const IcpSettings& settings);

} // namespace slamfuse::algorithms::kiss
