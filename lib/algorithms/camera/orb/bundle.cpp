#include "algorithms/camera/orb/bundle.hpp"

#include <ceres/ceres.h>
#include <ceres/rotation.h>
#include <map>
#include <set>

namespace slamfuse::algorithms::orb {

namespace {

struct Reprojection {
    double u, v, u_right, s;
    double fx, fy, cx, cy, bf;
    template <class T> bool operator()(const T* pose, const T* point, T* r) const {
        T p[3];
        ceres::AngleAxisRotatePoint(pose, point, p);
        for (int i = 0; i < 3; ++i)
            p[i] += pose[3 + i];
        if (p[2] < T(1e-6)) p[2] = T(1e-6);
        const T inv = T(1) / p[2];
        const T uh = fx * p[0] * inv + cx;
        r[0] = (uh - u) / s;
        r[1] = (fy * p[1] * inv + cy - v) / s;
        if (u_right >= 0) r[2] = (uh - bf * inv - u_right) / s;
        return true;
    }
};

using Block = std::array<double, 6>;

Block to_block(const Eigen::Isometry3d& T) {
    Block b;
    const Eigen::AngleAxisd aa(T.linear());
    const Eigen::Vector3d w = aa.angle() * aa.axis();
    for (int i = 0; i < 3; ++i)
        b[static_cast<std::size_t>(i)] = w[i], b[static_cast<std::size_t>(3 + i)] = T.translation()[i];
    return b;
}

Eigen::Isometry3d from_block(const Block& b) {
    const Eigen::Vector3d w(b[0], b[1], b[2]);
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    const double angle = w.norm();
    if (angle > 1e-12) T.linear() = Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
    T.translation() = Eigen::Vector3d(b[3], b[4], b[5]);
    return T;
}

} // namespace

int bundle_adjust(Map& map, const Pinhole& camera, const std::vector<double>& sigma,
                  const BundleSettings& settings) {
    const int n_kf = static_cast<int>(map.keyframes.size());
    if (settings.window <= 0 || n_kf < 2) return 0;
    const int first = std::max(0, n_kf - settings.window);
    // Points seen in the window; keyframes that see them (older ones within reach are fixed).
    std::set<int> points;
    for (int k = first; k < n_kf; ++k)
        for (int p : map.keyframes[static_cast<std::size_t>(k)].point)
            if (p >= 0 && !map.points[static_cast<std::size_t>(p)].bad) points.insert(p);
    const int reach = std::max(0, first - 3 * settings.window);
    std::map<int, Block> poses;
    std::map<int, std::array<double, 3>> xyz;
    for (int p : points) {
        const auto& X = map.points[static_cast<std::size_t>(p)].position;
        xyz[p] = {X.x(), X.y(), X.z()};
    }
    // The problem owns the cost functions; the two losses live here (one of them may go unused, and a
    // problem only frees the losses it was given).
    ceres::Problem::Options problem_options;
    problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    ceres::HuberLoss huber2(std::sqrt(5.991)), huber3(std::sqrt(7.815));
    ceres::HuberLoss* loss2 = &huber2;
    ceres::HuberLoss* loss3 = &huber3;
    std::set<int> fixed;
    int residuals = 0;
    for (int k = reach; k < n_kf; ++k) {
        const Keyframe& kf = map.keyframes[static_cast<std::size_t>(k)];
        for (std::size_t i = 0; i < kf.point.size(); ++i) {
            const int p = kf.point[i];
            if (p < 0 || !points.count(p)) continue;
            if (!poses.count(k)) poses[k] = to_block(kf.T_cw);
            const cv::KeyPoint& key = kf.keypoints[i];
            const Reprojection r{
                key.pt.x,   key.pt.y,  kf.u_right[i], sigma[static_cast<std::size_t>(key.octave)],
                camera.fx,  camera.fy, camera.cx,     camera.cy,
                settings.bf};
            if (r.u_right >= 0)
                problem.AddResidualBlock(
                    new ceres::AutoDiffCostFunction<Reprojection, 3, 6, 3>(new Reprojection(r)), loss3,
                    poses[k].data(), xyz[p].data());
            else
                problem.AddResidualBlock(
                    new ceres::AutoDiffCostFunction<Reprojection, 2, 6, 3>(new Reprojection(r)), loss2,
                    poses[k].data(), xyz[p].data());
            ++residuals;
            if (k < first) fixed.insert(k);
        }
    }
    if (residuals == 0) return 0;
    // The gauge: keyframes outside the window, else the oldest of the window (and the next for mono).
    if (static_cast<int>(fixed.size()) < settings.min_fixed)
        for (auto& [k, block] : poses)
            if (static_cast<int>(fixed.size()) < settings.min_fixed) fixed.insert(k);
    for (int k : fixed)
        if (poses.count(k)) problem.SetParameterBlockConstant(poses[k].data());
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::SPARSE_SCHUR;
    options.max_num_iterations = settings.iterations;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    for (auto& [k, block] : poses)
        if (!fixed.count(k)) map.keyframes[static_cast<std::size_t>(k)].T_cw = from_block(block);
    for (auto& [p, X] : xyz)
        map.points[static_cast<std::size_t>(p)].position = Eigen::Vector3d(X[0], X[1], X[2]);
    // Drop observations beyond the chi-square bound.
    int dropped = 0;
    for (auto& [k, block] : poses) {
        Keyframe& kf = map.keyframes[static_cast<std::size_t>(k)];
        for (std::size_t i = 0; i < kf.point.size(); ++i) {
            const int p = kf.point[i];
            if (p < 0 || !points.count(p)) continue;
            MapPoint& mp = map.points[static_cast<std::size_t>(p)];
            const Eigen::Vector3d pc = kf.T_cw * mp.position;
            const double s = sigma[static_cast<std::size_t>(kf.keypoints[i].octave)];
            double chi2 = 1e9;
            if (pc.z() > 1e-6) {
                const Eigen::Vector2d e =
                    (camera.project(pc) - Eigen::Vector2d(kf.keypoints[i].pt.x, kf.keypoints[i].pt.y)) / s;
                chi2 = e.squaredNorm();
                if (kf.u_right[i] >= 0) {
                    const double er = (camera.project(pc).x() - settings.bf / pc.z() - kf.u_right[i]) / s;
                    chi2 += er * er;
                }
            }
            if (chi2 > (kf.u_right[i] >= 0 ? 7.815 : 5.991)) {
                kf.point[i] = -1;
                if (--mp.observations <= 0) mp.bad = true;
                ++dropped;
            }
        }
    }
    return dropped;
}

} // namespace slamfuse::algorithms::orb
