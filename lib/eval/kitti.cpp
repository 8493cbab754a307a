#include "eval/kitti.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/LU>
#include <limits>
#include <numbers>

namespace slamfuse::eval {

using geometry::Pose3;

KittiResult kitti_segment_errors(const std::vector<Pose3>& gt, const std::vector<Pose3>& est,
                                 const KittiOptions& o) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double to_deg_per_100m = 180.0 / std::numbers::pi * 100.0;
    std::vector<double> d(gt.size(), 0.0);
    for (std::size_t i = 1; i < gt.size(); ++i)
        d[i] = d[i - 1] + (gt[i].translation() - gt[i - 1].translation()).norm();

    KittiResult r;
    std::vector<double> t_sum(o.lengths.size(), 0.0), r_sum(o.lengths.size(), 0.0);
    std::vector<std::size_t> count(o.lengths.size(), 0);
    double t_all = 0, r_all = 0;
    for (std::size_t f = 0; f < gt.size(); f += o.step) {
        for (std::size_t k = 0; k < o.lengths.size(); ++k) {
            const double L = o.lengths[k];
            const auto it = std::upper_bound(d.begin() + static_cast<std::ptrdiff_t>(f), d.end(), d[f] + L);
            if (it == d.end()) continue;
            const auto l = static_cast<std::size_t>(it - d.begin());
            // Full matrix inverses, as the devkit's Matrix::inv (files hold slightly non-orthonormal R).
            const Eigen::Matrix4d dg = gt[f].matrix().inverse() * gt[l].matrix();
            const Eigen::Matrix4d de = est[f].matrix().inverse() * est[l].matrix();
            const Eigen::Matrix4d E = de.inverse() * dg;
            const double te = E.block<3, 1>(0, 3).norm() / L;
            const double re = geometry::rotation_angle(Eigen::Matrix3d(E.block<3, 3>(0, 0))) / L;
            t_sum[k] += te, r_sum[k] += re, ++count[k];
            t_all += te, r_all += re, ++r.segments;
        }
    }
    r.t_err_pct = r.segments ? t_all / static_cast<double>(r.segments) * 100.0 : nan;
    r.r_err_deg_per_100m = r.segments ? r_all / static_cast<double>(r.segments) * to_deg_per_100m : nan;
    for (std::size_t k = 0; k < o.lengths.size(); ++k) {
        const double c = static_cast<double>(count[k]);
        r.per_length.push_back({o.lengths[k], count[k], count[k] ? t_sum[k] / c * 100.0 : nan,
                                count[k] ? r_sum[k] / c * to_deg_per_100m : nan});
    }
    return r;
}

} // namespace slamfuse::eval
