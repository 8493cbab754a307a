#include "eval/kitti.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/LU>
#include <limits>
#include <numbers>

namespace slamfuse::eval {

using geometry::Pose3;

std::vector<KittiSegment> kitti_segments(const std::vector<Pose3>& gt, const std::vector<Pose3>& est,
                                         const KittiOptions& o) {
    std::vector<double> d(gt.size(), 0.0);
    for (std::size_t i = 1; i < gt.size(); ++i)
        d[i] = d[i - 1] + (gt[i].translation() - gt[i - 1].translation()).norm();
    std::vector<KittiSegment> out;
    for (std::size_t f = 0; f < gt.size(); f += o.step) {
        for (const double L : o.lengths) {
            const auto it = std::upper_bound(d.begin() + static_cast<std::ptrdiff_t>(f), d.end(), d[f] + L);
            if (it == d.end()) continue;
            const auto l = static_cast<std::size_t>(it - d.begin());
            // Full matrix inverses, as the devkit's Matrix::inv (files hold slightly non-orthonormal R).
            const Eigen::Matrix4d dg = gt[f].matrix().inverse() * gt[l].matrix();
            const Eigen::Matrix4d de = est[f].matrix().inverse() * est[l].matrix();
            const Eigen::Matrix4d E = de.inverse() * dg;
            const double te = E.block<3, 1>(0, 3).norm() / L;
            const double re = geometry::rotation_angle(Eigen::Matrix3d(E.block<3, 3>(0, 0))) / L;
            out.push_back({f, L, te, re, L / (o.frame_period_s * static_cast<double>(l - f + 1))});
        }
    }
    return out;
}

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kDegPer100m = 180.0 / std::numbers::pi * 100.0;

} // namespace

KittiResult kitti_summary(const std::vector<KittiSegment>& segments, const KittiOptions& o) {
    struct Sum {
        double t = 0, r = 0;
        std::size_t n = 0;
        void add(const KittiSegment& s) { t += s.t_err, r += s.r_err, ++n; }
        double t_pct(std::size_t least) const {
            return n >= least ? t / static_cast<double>(n) * 100.0 : kNan;
        }
        double r_deg(std::size_t least) const {
            return n >= least ? r / static_cast<double>(n) * kDegPer100m : kNan;
        }
    };
    Sum all;
    std::vector<Sum> by_length(o.lengths.size());
    std::vector<double> bins;
    for (int b = 2; b < 25; b += 2) // the devkit: for (float speed = 2; speed < 25; speed += 2)
        bins.push_back(b);
    std::vector<Sum> by_speed(bins.size());
    for (const KittiSegment& s : segments) {
        all.add(s);
        for (std::size_t k = 0; k < o.lengths.size(); ++k)
            if (s.length == o.lengths[k]) by_length[k].add(s);
        for (std::size_t k = 0; k < bins.size(); ++k)
            if (std::abs(s.speed - bins[k]) < 2.0) by_speed[k].add(s);
    }
    KittiResult r;
    r.segments = all.n;
    r.t_err_pct = all.t_pct(1);
    r.r_err_deg_per_100m = all.r_deg(1);
    for (std::size_t k = 0; k < o.lengths.size(); ++k)
        r.per_length.push_back({o.lengths[k], by_length[k].n, by_length[k].t_pct(1), by_length[k].r_deg(1)});
    for (std::size_t k = 0; k < bins.size(); ++k)
        r.per_speed.push_back({bins[k], by_speed[k].n, by_speed[k].t_pct(3), by_speed[k].r_deg(3)});
    return r;
}

KittiResult kitti_segment_errors(const std::vector<Pose3>& gt, const std::vector<Pose3>& est,
                                 const KittiOptions& o) {
    return kitti_summary(kitti_segments(gt, est, o), o);
}

} // namespace slamfuse::eval
