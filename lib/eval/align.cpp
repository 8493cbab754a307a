#include "eval/align.hpp"

#include <cmath>
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <limits>
#include <stdexcept>

namespace slamfuse::eval {

using geometry::Pose3;
using geometry::Sim3;

std::string to_string(Alignment a) {
    switch (a) {
    case Alignment::None:
        return "none";
    case Alignment::Origin:
        return "origin";
    case Alignment::Se3:
        return "se3";
    case Alignment::Sim3:
        return "sim3";
    case Alignment::Scale:
        return "scale";
    case Alignment::PosYaw:
        return "posyaw";
    }
    return "?";
}

Alignment alignment_from_string(const std::string& name) {
    for (auto a : {Alignment::None, Alignment::Origin, Alignment::Se3, Alignment::Sim3, Alignment::Scale,
                   Alignment::PosYaw})
        if (to_string(a) == name) return a;
    throw std::invalid_argument("unknown alignment '" + name + "' (se3, sim3, scale, posyaw, origin, none)");
}

Sim3 umeyama(const std::vector<Eigen::Vector3d>& src, const std::vector<Eigen::Vector3d>& dst,
             bool with_scale) {
    const std::size_t n = src.size();
    if (n < 3 || dst.size() != n)
        throw std::runtime_error("too few pairs for an alignment: " + std::to_string(n) + " (need 3)");
    Eigen::Vector3d mu_s = Eigen::Vector3d::Zero(), mu_d = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i)
        mu_s += src[i], mu_d += dst[i];
    mu_s /= static_cast<double>(n);
    mu_d /= static_cast<double>(n);
    Eigen::Matrix3d sigma = Eigen::Matrix3d::Zero();
    double var_s = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Eigen::Vector3d a = src[i] - mu_s, b = dst[i] - mu_d;
        sigma += b * a.transpose();
        var_s += a.squaredNorm();
    }
    sigma /= static_cast<double>(n);
    var_s /= static_cast<double>(n);
    if (!(var_s > 0)) throw std::runtime_error("cannot align: all estimated positions are the same");
    Eigen::JacobiSVD<Eigen::Matrix3d> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Vector3d d = svd.singularValues();
    if (d(1) <= 1e-12 * std::max(1.0, d(0)))
        throw std::runtime_error("cannot align: the estimated positions are degenerate (all on one line): "
                                 "use --align origin or none");
    Eigen::Matrix3d W = Eigen::Matrix3d::Identity();
    if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0) W(2, 2) = -1;
    Sim3 S;
    S.rotation = svd.matrixU() * W * svd.matrixV().transpose();
    S.scale = with_scale ? (d.asDiagonal() * W).trace() / var_s : 1.0;
    S.translation = mu_d - S.scale * S.rotation * mu_s;
    return S;
}

namespace {

std::size_t pairs_used(std::size_t n, const AlignOptions& options) {
    return options.first_n > 0 ? std::min<std::size_t>(n, static_cast<std::size_t>(options.first_n)) : n;
}

} // namespace

double line_spread(const std::vector<Eigen::Vector3d>& points) {
    if (points.empty()) return 0;
    Eigen::Vector3d mu = Eigen::Vector3d::Zero();
    for (const auto& p : points)
        mu += p;
    mu /= static_cast<double>(points.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (const auto& p : points)
        C += (p - mu) * (p - mu).transpose();
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvalues(); // ascending
    return ev(2) > 0 ? std::sqrt(std::max(ev(1), 0.0) / ev(2)) : 0;
}

double alignment_spread(const std::vector<Pose3>& gt, const std::vector<Pose3>& est,
                        const AlignOptions& options) {
    if (options.method != Alignment::Se3 && options.method != Alignment::Sim3)
        return std::numeric_limits<double>::quiet_NaN();
    const std::size_t n = pairs_used(std::min(gt.size(), est.size()), options);
    std::vector<Eigen::Vector3d> g(n), e(n);
    for (std::size_t i = 0; i < n; ++i)
        g[i] = gt[i].translation(), e[i] = est[i].translation();
    return std::min(line_spread(g), line_spread(e));
}

double best_yaw(const Eigen::Matrix3d& C) {
    const double A = C(0, 1) - C(1, 0), B = C(0, 0) + C(1, 1);
    if (A == 0 && B == 0)
        throw std::runtime_error("cannot align posyaw: no horizontal motion (or orientation) to fix the yaw");
    return std::atan2(A, B);
}

Sim3 posyaw_alignment(const std::vector<Pose3>& gt, const std::vector<Pose3>& est, long first_n) {
    Sim3 S;
    if (first_n == 1) {
        S.rotation = Eigen::AngleAxisd(best_yaw(est[0].linear() * gt[0].linear().transpose()),
                                       Eigen::Vector3d::UnitZ())
                         .toRotationMatrix();
        S.translation = gt[0].translation() - S.rotation * est[0].translation();
        return S;
    }
    const std::size_t n = pairs_used(est.size(), {Alignment::PosYaw, first_n});
    Eigen::Vector3d mu_e = Eigen::Vector3d::Zero(), mu_g = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i)
        mu_e += est[i].translation(), mu_g += gt[i].translation();
    mu_e /= static_cast<double>(n);
    mu_g /= static_cast<double>(n);
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for (std::size_t i = 0; i < n; ++i)
        C += (est[i].translation() - mu_e) * (gt[i].translation() - mu_g).transpose();
    S.rotation = Eigen::AngleAxisd(best_yaw(C), Eigen::Vector3d::UnitZ()).toRotationMatrix();
    S.translation = mu_g - S.rotation * mu_e;
    return S;
}

Sim3 alignment(const std::vector<Pose3>& gt, const std::vector<Pose3>& est, const AlignOptions& options) {
    if (gt.empty()) throw std::runtime_error("no pairs to align");
    const std::size_t n = pairs_used(est.size(), options);
    Sim3 S;
    switch (options.method) {
    case Alignment::None:
        return S;
    case Alignment::Origin: {
        const Pose3 T = gt[0] * est[0].inverse();
        S.rotation = T.linear();
        S.translation = T.translation();
        return S;
    }
    case Alignment::Se3:
    case Alignment::Sim3:
    case Alignment::Scale: {
        std::vector<Eigen::Vector3d> src(n), dst(n);
        for (std::size_t i = 0; i < n; ++i)
            src[i] = est[i].translation(), dst[i] = gt[i].translation();
        const Sim3 U = umeyama(src, dst, options.method != Alignment::Se3);
        if (options.method != Alignment::Scale) return U;
        S.scale = U.scale;
        return S;
    }
    case Alignment::PosYaw:
        return posyaw_alignment(gt, est, options.first_n);
    }
    return S;
}

} // namespace slamfuse::eval
