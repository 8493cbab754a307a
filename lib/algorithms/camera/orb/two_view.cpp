#include "algorithms/camera/orb/two_view.hpp"

#include "algorithms/camera/orb/matching.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/SVD>
#include <numbers>
#include <opencv2/calib3d.hpp>

namespace slamfuse::algorithms::orb {

namespace {
Eigen::Vector2d pixel(const cv::KeyPoint& k) {
    return {k.pt.x, k.pt.y};
}
} // namespace

std::optional<Eigen::Vector3d> triangulate(const Eigen::Isometry3d& T_aw, const Eigen::Isometry3d& T_bw,
                                           const Eigen::Vector2d& pa, const Eigen::Vector2d& pb,
                                           const Pinhole& camera, double max_px, double min_parallax_rad) {
    // Rows x P3 - P1, y P3 - P2 of each view in normalised coordinates, null vector by SVD.
    const Eigen::Vector2d na((pa.x() - camera.cx) / camera.fx, (pa.y() - camera.cy) / camera.fy);
    const Eigen::Vector2d nb((pb.x() - camera.cx) / camera.fx, (pb.y() - camera.cy) / camera.fy);
    const Eigen::Matrix<double, 3, 4> Pa = T_aw.matrix().topRows<3>(), Pb = T_bw.matrix().topRows<3>();
    Eigen::Matrix4d A;
    A.row(0) = na.x() * Pa.row(2) - Pa.row(0);
    A.row(1) = na.y() * Pa.row(2) - Pa.row(1);
    A.row(2) = nb.x() * Pb.row(2) - Pb.row(0);
    A.row(3) = nb.y() * Pb.row(2) - Pb.row(1);
    const Eigen::Vector4d h = Eigen::JacobiSVD<Eigen::Matrix4d>(A, Eigen::ComputeFullV).matrixV().col(3);
    if (std::abs(h[3]) < 1e-12) return std::nullopt;
    const Eigen::Vector3d X = h.head<3>() / h[3];
    const Eigen::Vector3d xa = T_aw * X, xb = T_bw * X;
    if (xa.z() <= 0 || xb.z() <= 0) return std::nullopt;
    if ((camera.project(xa) - pa).norm() > max_px || (camera.project(xb) - pb).norm() > max_px)
        return std::nullopt;
    const Eigen::Vector3d ca = T_aw.inverse().translation(), cb = T_bw.inverse().translation();
    const double cos_parallax = (X - ca).normalized().dot((X - cb).normalized());
    if (cos_parallax > std::cos(min_parallax_rad)) return std::nullopt;
    return X;
}

TwoViewStatus two_view(const Frame& a, const Frame& b, const Pinhole& camera, const OrbConfig& config,
                       TwoView& out) {
    const std::vector<Match> m =
        match_brute_force(b.descriptors, a.descriptors, config.match_distance, config.match_ratio);
    if (static_cast<int>(m.size()) < config.init_matches) return TwoViewStatus::FewMatches;
    std::vector<cv::Point2d> pa, pb;
    for (const Match& x : m) {
        pa.push_back(a.keypoints[static_cast<std::size_t>(x.point)].pt);
        pb.push_back(b.keypoints[static_cast<std::size_t>(x.keypoint)].pt);
    }
    const cv::Mat K(camera.K());
    cv::Mat mask, R, t;
    try {
        const cv::Mat E = cv::findEssentialMat(pa, pb, K, cv::RANSAC, 0.999, 1.0, mask);
        if (E.rows != 3 || E.cols != 3) return TwoViewStatus::FewMatches;
        cv::recoverPose(E, pa, pb, K, R, t, mask);
    } catch (const cv::Exception&) {
        return TwoViewStatus::FewMatches;
    }
    Eigen::Isometry3d T_ba = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 3; ++i) {
        T_ba.translation()[i] = t.at<double>(i);
        for (int j = 0; j < 3; ++j)
            T_ba.linear()(i, j) = R.at<double>(i, j);
    }
    out = {T_ba, {}, {}};
    std::vector<double> parallax;
    const double min_parallax = 0.25 * std::numbers::pi / 180;
    const Eigen::Vector3d cb = T_ba.inverse().translation(); // b's centre in a's frame
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (!mask.at<unsigned char>(static_cast<int>(i))) continue;
        const auto X = triangulate(Eigen::Isometry3d::Identity(), T_ba, {pa[i].x, pa[i].y},
                                   {pb[i].x, pb[i].y}, camera, 4.0, min_parallax);
        if (!X) continue;
        out.pairs.emplace_back(m[i].point, m[i].keypoint);
        out.points.push_back(*X);
        parallax.push_back(std::acos(std::clamp(X->normalized().dot((*X - cb).normalized()), -1.0, 1.0)));
    }
    if (static_cast<int>(out.points.size()) < config.init_matches / 2) return TwoViewStatus::FewMatches;
    std::nth_element(parallax.begin(), parallax.begin() + static_cast<long>(parallax.size() / 2),
                     parallax.end());
    if (parallax[parallax.size() / 2] < needed_parallax_deg(cb, config) * std::numbers::pi / 180)
        return TwoViewStatus::LowParallax;
    return TwoViewStatus::Ok;
}

double needed_parallax_deg(const Eigen::Vector3d& baseline, const OrbConfig& config) {
    const double off_axis_deg =
        std::acos(std::clamp(std::abs(baseline.normalized().z()), 0.0, 1.0)) * 180 / std::numbers::pi;
    return off_axis_deg <= kForwardConeDeg ? config.init_forward_parallax_deg : config.init_parallax_deg;
}

int triangulate_new(Map& map, int newer, int older, const Pinhole& camera, const OrbConfig& config,
                    const std::vector<double>& sigma) {
    Keyframe& kn = map.keyframes[static_cast<std::size_t>(newer)];
    Keyframe& ko = map.keyframes[static_cast<std::size_t>(older)];
    std::vector<int> free_n, free_o;
    cv::Mat dn, d_o;
    for (std::size_t i = 0; i < kn.point.size(); ++i)
        if (kn.point[i] < 0)
            free_n.push_back(static_cast<int>(i)), dn.push_back(kn.descriptors.row(static_cast<int>(i)));
    for (std::size_t i = 0; i < ko.point.size(); ++i)
        if (ko.point[i] < 0)
            free_o.push_back(static_cast<int>(i)), d_o.push_back(ko.descriptors.row(static_cast<int>(i)));
    if (dn.empty() || d_o.empty()) return 0;
    int made = 0;
    const double min_parallax = 1.0 * std::numbers::pi / 180;
    for (const Match& m : match_brute_force(dn, d_o, config.match_distance, config.match_ratio)) {
        const int in = free_n[static_cast<std::size_t>(m.keypoint)],
                  io = free_o[static_cast<std::size_t>(m.point)];
        const cv::KeyPoint& a = kn.keypoints[static_cast<std::size_t>(in)];
        const cv::KeyPoint& b = ko.keypoints[static_cast<std::size_t>(io)];
        const double px = 2.5 * sigma[static_cast<std::size_t>(std::max(a.octave, b.octave))];
        const auto X = triangulate(kn.T_cw, ko.T_cw, pixel(a), pixel(b), camera, px, min_parallax);
        if (!X) continue;
        const int id = static_cast<int>(map.points.size());
        map.points.push_back({*X, kn.descriptors.row(in).clone(), 2, false});
        kn.point[static_cast<std::size_t>(in)] = id;
        ko.point[static_cast<std::size_t>(io)] = id;
        ++made;
    }
    return made;
}

} // namespace slamfuse::algorithms::orb
