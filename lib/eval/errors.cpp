#include "eval/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace slamfuse::eval {

using geometry::Pose3;

void PoseErrors::add(const Pose3& E) {
    trans.push_back(E.translation().norm());
    rot_deg.push_back(geometry::rotation_angle(E) * 180.0 / std::numbers::pi);
    full.push_back((E.matrix() - Eigen::Matrix4d::Identity()).norm());
}

PoseErrors absolute_errors(const std::vector<Pose3>& gt, const std::vector<Pose3>& est) {
    PoseErrors e;
    for (std::size_t i = 0; i < est.size(); ++i)
        e.add(gt[i].inverse() * est[i]);
    return e;
}

std::string to_string(DeltaUnit u) {
    switch (u) {
    case DeltaUnit::Frames:
        return "f";
    case DeltaUnit::Metres:
        return "m";
    case DeltaUnit::Seconds:
        return "s";
    case DeltaUnit::Degrees:
        return "deg";
    }
    return "?";
}

DeltaUnit delta_unit_from_string(const std::string& name) {
    for (auto u : {DeltaUnit::Frames, DeltaUnit::Metres, DeltaUnit::Seconds, DeltaUnit::Degrees})
        if (to_string(u) == name) return u;
    throw std::invalid_argument("unknown --rpe-unit '" + name + "' (f, m, s, deg)");
}

namespace {

/// Accumulated quantity a_k (a_0 = 0) and the increment of each step.
std::vector<double> accumulated(const std::vector<Pose3>& poses, const std::vector<std::int64_t>& stamps,
                                DeltaUnit unit) {
    std::vector<double> a(poses.size(), 0.0);
    for (std::size_t k = 1; k < poses.size(); ++k) {
        double step = 0;
        if (unit == DeltaUnit::Metres)
            step = (poses[k].translation() - poses[k - 1].translation()).norm();
        else if (unit == DeltaUnit::Seconds)
            step = static_cast<double>(stamps[k] - stamps[k - 1]) * 1e-9;
        else
            step = geometry::rotation_angle(poses[k - 1].linear().transpose() * poses[k].linear()) * 180.0 /
                   std::numbers::pi;
        a[k] = a[k - 1] + step;
    }
    return a;
}

} // namespace

IndexPairs rpe_pairs(const std::vector<Pose3>& poses, const std::vector<std::int64_t>& stamps,
                     const RpeOptions& o) {
    IndexPairs pairs;
    const std::size_t n = poses.size();
    if (!(o.delta > 0)) throw std::invalid_argument("--rpe-delta must be > 0");
    if (o.unit == DeltaUnit::Frames) {
        if (o.delta != std::floor(o.delta))
            throw std::invalid_argument("--rpe-delta in frames must be a whole number");
        const auto d = static_cast<std::size_t>(o.delta);
        if (o.all_pairs)
            for (std::size_t i = 0; i + d < n; ++i)
                pairs.emplace_back(i, i + d);
        else
            for (std::size_t i = 0; i + d < n; i += d)
                pairs.emplace_back(i, i + d);
        return pairs;
    }
    if (o.unit == DeltaUnit::Seconds && stamps.size() != n)
        throw std::invalid_argument("--rpe-unit s needs timestamps");
    const std::vector<double> a = accumulated(poses, stamps, o.unit);
    if (!o.all_pairs) {
        std::vector<std::size_t> ids;
        double since = 0;
        for (std::size_t k = 0; k < n; ++k) {
            if (k > 0) since += a[k] - a[k - 1];
            if (since >= o.delta) ids.push_back(k), since = 0;
        }
        for (std::size_t k = 1; k < ids.size(); ++k)
            pairs.emplace_back(ids[k - 1], ids[k]);
        return pairs;
    }
    const double tol = o.rel_tolerance * o.delta;
    for (std::size_t i = 0; i + 1 < n; ++i) {
        // First j > i with a_j nearest to a_i + delta (numpy argmin: the first of equal minima).
        const double target = a[i] + o.delta;
        const auto begin = a.begin() + static_cast<std::ptrdiff_t>(i + 1);
        auto it = std::lower_bound(begin, a.end(), target);
        std::size_t best = n;
        if (it != a.end()) best = static_cast<std::size_t>(it - a.begin());
        if (it != begin) {
            const double below = *(it - 1);
            const auto first_equal = std::lower_bound(begin, it, below);
            const auto j = static_cast<std::size_t>(first_equal - a.begin());
            if (best == n || std::abs(below - target) <= std::abs(a[best] - target)) best = j;
        }
        if (best < n && std::abs(a[best] - target) <= tol) pairs.emplace_back(i, best);
    }
    return pairs;
}

PoseErrors relative_errors(const std::vector<Pose3>& gt, const std::vector<Pose3>& est,
                           const IndexPairs& pairs) {
    PoseErrors e;
    for (const auto& [i, j] : pairs) {
        const Pose3 dg = gt[i].inverse() * gt[j];
        const Pose3 de = est[i].inverse() * est[j];
        e.add(dg.inverse() * de);
    }
    return e;
}

} // namespace slamfuse::eval
