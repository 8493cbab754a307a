#include "eval/subtrajectory.hpp"

#include "eval/projection.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/LU>
#include <numbers>
#include <stdexcept>

namespace slamfuse::eval {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

/// For each start i, the first j >= i with |d_j - (d_i + L)| smallest, when below max_diff.
std::vector<std::pair<std::size_t, std::size_t>> pairs_at(const std::vector<double>& d, double L,
                                                          double max_diff) {
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t i = 0; i < d.size(); ++i) {
        const double target = d[i] + L;
        const auto begin = d.begin() + static_cast<std::ptrdiff_t>(i);
        const auto it = std::lower_bound(begin, d.end(), target);
        std::size_t best = d.size();
        double error = max_diff;
        if (it != begin) { // the last value below the target, taken at its first occurrence
            const auto first = std::lower_bound(begin, it, *(it - 1));
            if (target - *first < error)
                best = static_cast<std::size_t>(first - d.begin()), error = target - *first;
        }
        if (it != d.end() && *it - target < error) best = static_cast<std::size_t>(it - d.begin());
        if (best < d.size()) pairs.emplace_back(i, best);
    }
    return pairs;
}

} // namespace

SubtrajectoryOptions parse_subtrajectory_lengths(const std::string& list) {
    SubtrajectoryOptions o;
    o.fractions.clear();
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t end = std::min(list.find(',', start), list.size());
        std::string item = list.substr(start, end - start);
        start = end + 1;
        const bool percent = !item.empty() && item.back() == '%';
        if (percent) item.pop_back();
        double v = 0;
        std::size_t used = 0;
        try {
            v = std::stod(item, &used);
        } catch (const std::exception&) {
            used = 0;
        }
        if (item.empty() || used != item.size() || !(v > 0) || (percent && v > 100) || !std::isfinite(v))
            throw std::invalid_argument(
                "bad --subtraj-lengths '" + list +
                "': give lengths in metres (5,10) or percentages of the path (10%,20%)");
        (percent ? o.fractions : o.lengths_m).push_back(percent ? v / 100.0 : v);
    }
    if (!o.fractions.empty() && !o.lengths_m.empty())
        throw std::invalid_argument("bad --subtraj-lengths '" + list + "': metres or percentages, not both");
    return o;
}

SubtrajectoryResult subtrajectory_errors(const std::vector<geometry::Pose3>& gt,
                                         const std::vector<geometry::Pose3>& est, double gt_path_length,
                                         double scale, const SubtrajectoryOptions& o) {
    SubtrajectoryResult r;
    r.path_length = gt_path_length;
    r.scale = scale;
    std::vector<double> lengths = o.lengths_m;
    if (lengths.empty())
        for (const double f : o.fractions)
            lengths.push_back(std::trunc(f * gt_path_length * 100.0) / 100.0);
    std::vector<double> d(gt.size(), 0.0);
    for (std::size_t i = 1; i < gt.size(); ++i)
        d[i] = d[i - 1] + (gt[i].translation() - gt[i - 1].translation()).norm();
    for (const double L : lengths) {
        SubtrajectoryLength out;
        out.length = L;
        auto pairs = pairs_at(d, L, o.max_diff_ratio * L);
        if (pairs.size() < 2) pairs.clear();
        out.pairs = pairs.size();
        std::vector<double> trans, trans_pct, rot, yaw, gravity, rot_per_m;
        for (const auto& [i, j] : pairs) {
            Eigen::Matrix4d dE = est[i].matrix().inverse() * est[j].matrix();
            dE.block<3, 1>(0, 3) *= scale;
            const Eigen::Matrix4d dG = gt[i].matrix().inverse() * gt[j].matrix();
            const Eigen::Matrix4d X = dG.inverse() * dE;
            Eigen::Matrix4d Rj = Eigen::Matrix4d::Identity();
            Rj.block<3, 3>(0, 0) = est[j].linear();
            const Eigen::Matrix4d W = Rj * X * Rj.inverse();
            const Eigen::Matrix3d RW = W.block<3, 3>(0, 0);
            const Eigen::Vector3d e = euler_sxyz(RW) * kDeg;
            trans.push_back(W.block<3, 1>(0, 3).norm());
            trans_pct.push_back(trans.back() / L * 100.0);
            rot.push_back(geometry::rotation_angle(RW) * kDeg);
            rot_per_m.push_back(rot.back() / L);
            yaw.push_back(std::abs(e(2)));
            gravity.push_back(std::sqrt(e(0) * e(0) + e(1) * e(1)));
        }
        out.trans = statistics(trans);
        out.trans_values = trans;
        out.trans_pct = statistics(trans_pct);
        out.rot_deg = statistics(rot);
        out.yaw_deg = statistics(yaw);
        out.gravity_deg = statistics(gravity);
        out.rot_deg_per_m = statistics(rot_per_m);
        r.lengths.push_back(out);
    }
    return r;
}

} // namespace slamfuse::eval
