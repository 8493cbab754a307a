#include "eval/associate.hpp"
#include <unordered_map>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <tuple>

namespace slamfuse::eval {

using geometry::Pose3;
using geometry::Trajectory;

std::string to_string(Association a) {
    switch (a) {
    case Association::Nearest:
        return "nearest";
    case Association::Greedy:
        return "greedy";
    case Association::Interpolate:
        return "interpolate";
    case Association::Index:
        return "index";
    case Association::Frame:
        return "frame";
    }
    return "?";
}

Association association_from_string(const std::string& name) {
    for (auto a : {Association::Nearest, Association::Greedy, Association::Interpolate, Association::Index,
                   Association::Frame})
        if (to_string(a) == name) return a;
    throw std::invalid_argument("unknown association '" + name +
                                "' (nearest, greedy, interpolate, index, frame)");
}

Pose3 interpolate(const Pose3& a, const Pose3& b, double f) {
    const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
    return geometry::make_pose((1 - f) * a.translation() + f * b.translation(), qa.slerp(f, qb));
}

namespace {

/// Index of the stamp in `stamps` (sorted) nearest to t; the earlier one on a tie.
std::size_t nearest(const std::vector<std::int64_t>& stamps, std::int64_t t) {
    const auto it = std::lower_bound(stamps.begin(), stamps.end(), t);
    if (it == stamps.begin()) return 0;
    if (it == stamps.end()) return stamps.size() - 1;
    const auto after = static_cast<std::size_t>(it - stamps.begin());
    return (t - stamps[after - 1]) <= (stamps[after] - t) ? after - 1 : after;
}

void add(Matched& m, const Pose3& g, const Trajectory& est, std::size_t e) {
    m.gt.push_back(g);
    m.est.push_back(est.poses[e]);
    m.est_index.push_back(e);
    m.stamp_ns.push_back(est.stamps_ns[e]);
}

Matched by_nearest(const Trajectory& gt, const Trajectory& est, std::int64_t max_dt) {
    Matched m;
    const bool est_shorter = est.size() <= gt.size();
    const Trajectory& shorter = est_shorter ? est : gt;
    const Trajectory& longer = est_shorter ? gt : est;
    for (std::size_t i = 0; i < shorter.size(); ++i) {
        const std::size_t j = nearest(longer.stamps_ns, shorter.stamps_ns[i]);
        if (std::llabs(longer.stamps_ns[j] - shorter.stamps_ns[i]) > max_dt) continue;
        if (est_shorter)
            add(m, gt.poses[j], est, i);
        else
            add(m, gt.poses[i], est, j);
    }
    return m;
}

Matched by_greedy(const Trajectory& gt, const Trajectory& est, std::int64_t max_dt) {
    // Candidates within the window, found with a sliding pointer: O(n + candidates), then sorted.
    std::vector<std::tuple<std::int64_t, std::size_t, std::size_t>> candidates; // |dt|, gt, est
    std::size_t lo = 0;
    for (std::size_t e = 0; e < est.size(); ++e) {
        const std::int64_t t = est.stamps_ns[e];
        while (lo < gt.size() && gt.stamps_ns[lo] <= t - max_dt)
            ++lo;
        for (std::size_t g = lo; g < gt.size() && gt.stamps_ns[g] < t + max_dt; ++g)
            candidates.emplace_back(std::llabs(gt.stamps_ns[g] - t), g, e);
    }
    std::sort(candidates.begin(), candidates.end(), [&](const auto& a, const auto& b) {
        // associate.py sorts (diff, first stamp, second stamp).
        return std::tie(std::get<0>(a), std::get<1>(a), std::get<2>(a)) <
               std::tie(std::get<0>(b), std::get<1>(b), std::get<2>(b));
    });
    std::vector<char> gt_used(gt.size(), 0), est_used(est.size(), 0);
    std::vector<std::pair<std::size_t, std::size_t>> pairs; // est, gt
    for (const auto& [dt, g, e] : candidates)
        if (!gt_used[g] && !est_used[e]) gt_used[g] = est_used[e] = 1, pairs.emplace_back(e, g);
    std::sort(pairs.begin(), pairs.end());
    Matched m;
    for (const auto& [e, g] : pairs)
        add(m, gt.poses[g], est, e);
    return m;
}

Matched by_interpolation(const Trajectory& gt, const Trajectory& est, std::int64_t max_dt) {
    Matched m;
    for (std::size_t e = 0; e < est.size(); ++e) {
        const std::int64_t t = est.stamps_ns[e];
        const auto it = std::lower_bound(gt.stamps_ns.begin(), gt.stamps_ns.end(), t);
        if (it == gt.stamps_ns.end()) continue;
        const auto b = static_cast<std::size_t>(it - gt.stamps_ns.begin());
        if (*it == t) {
            add(m, gt.poses[b], est, e);
            continue;
        }
        if (b == 0) continue;
        const std::int64_t ta = gt.stamps_ns[b - 1], tb = gt.stamps_ns[b];
        if (t - ta > max_dt || tb - t > max_dt) continue;
        const double f = static_cast<double>(t - ta) / static_cast<double>(tb - ta);
        add(m, interpolate(gt.poses[b - 1], gt.poses[b], f), est, e);
    }
    return m;
}

} // namespace

Matched associate(const Trajectory& gt, const Trajectory& est, const AssociateOptions& options,
                  std::int64_t est_offset_ns) {
    Association method = options.method;
    if (method == Association::Frame)
        throw std::invalid_argument("association by frame id needs stream mode (see ground_truth_of_frames)");
    if (!gt.has_stamps() && !est.has_stamps()) method = Association::Index;
    if (method == Association::Index) {
        if (gt.size() != est.size())
            throw std::runtime_error("matching by index needs as many estimates as ground-truth poses (" +
                                     std::to_string(est.size()) + " vs " + std::to_string(gt.size()) +
                                     "); give timestamps (--est-times, --gt-times)");
        Matched m;
        m.gt = gt.poses;
        m.est = est.poses;
        for (std::size_t i = 0; i < est.size(); ++i)
            m.est_index.push_back(i);
        if (est.has_stamps()) m.stamp_ns = est.stamps_ns;
        return m;
    }
    if (!gt.has_stamps()) throw std::runtime_error(gt.source + " has no timestamps (KITTI): give --gt-times");
    if (!est.has_stamps())
        throw std::runtime_error(est.source + " has no timestamps (KITTI): give --est-times");
    if (!(options.max_dt >= 0)) throw std::invalid_argument("--max-dt must be >= 0");
    const auto max_dt = static_cast<std::int64_t>(std::llround(options.max_dt * 1e9));
    const auto by_time = [&](const Trajectory& e) {
        switch (method) {
        case Association::Greedy:
            return by_greedy(gt, e, max_dt);
        case Association::Interpolate:
            return by_interpolation(gt, e, max_dt);
        default:
            return by_nearest(gt, e, max_dt);
        }
    };
    if (est_offset_ns == 0) return by_time(est);
    // evo shifts a copy of the stamps for matching only: pair on t + offset, report t.
    Trajectory shifted = est;
    for (auto& t : shifted.stamps_ns)
        t += est_offset_ns;
    Matched m = by_time(shifted);
    for (auto& t : m.stamp_ns)
        t -= est_offset_ns;
    return m;
}

Trajectory ground_truth_of_frames(const Trajectory& gt, const std::vector<std::uint64_t>& gt_frames,
                                  const Trajectory& est, const std::vector<std::uint64_t>& est_frames,
                                  std::size_t& unmatched) {
    std::unordered_map<std::uint64_t, std::vector<std::size_t>> by_frame;
    for (std::size_t g = 0; g < gt.size(); ++g)
        by_frame[gt_frames[g]].push_back(g);
    Trajectory out;
    out.source = gt.source;
    unmatched = 0;
    for (std::size_t e = 0; e < est.size(); ++e) {
        const auto it = by_frame.find(est_frames[e]);
        if (it == by_frame.end()) {
            ++unmatched;
            continue;
        }
        const std::int64_t t = est.stamps_ns[e];
        const std::size_t best = *std::min_element(it->second.begin(), it->second.end(), [&](auto a, auto b) {
            return std::llabs(gt.stamps_ns[a] - t) < std::llabs(gt.stamps_ns[b] - t);
        });
        out.stamps_ns.push_back(t);
        out.poses.push_back(gt.poses[best]);
    }
    return out;
}

std::vector<double> pair_times(const Matched& m) {
    std::vector<double> t(m.size());
    const bool stamped = m.stamp_ns.size() == m.size();
    for (std::size_t i = 0; i < m.size(); ++i)
        t[i] =
            stamped ? static_cast<double>(m.stamp_ns[i] - m.stamp_ns.front()) * 1e-9 : static_cast<double>(i);
    return t;
}

} // namespace slamfuse::eval
