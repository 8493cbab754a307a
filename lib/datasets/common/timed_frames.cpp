#include "datasets/common/timed_frames.hpp"

#include "datasets/common/output.hpp"
#include "geometry/se3.hpp"

#include <algorithm>

namespace slamfuse::datasets {

namespace {

/// Pose at `t` between the poses around it (linear position, slerp rotation); false outside the span.
bool interpolate(const geometry::Trajectory& gt, std::int64_t t, stream::Pose& out) {
    const auto& s = gt.stamps_ns;
    const auto it = std::lower_bound(s.begin(), s.end(), t);
    if (it == s.end() || (it == s.begin() && *it != t)) return false;
    const std::size_t j = std::size_t(it - s.begin());
    if (*it == t) {
        out = geometry::to_stream(gt.poses[j]);
        return true;
    }
    const double a = double(t - s[j - 1]) / double(s[j] - s[j - 1]);
    const Eigen::Quaterniond q0(gt.poses[j - 1].linear()), q1(gt.poses[j].linear());
    const Eigen::Vector3d p = (1 - a) * gt.poses[j - 1].translation() + a * gt.poses[j].translation();
    out = geometry::to_stream(geometry::make_pose(p, q0.slerp(a, q1)));
    return true;
}

} // namespace

void write_timed_frames(ConvertContext& out, const FramePlan& plan, const TimedFrames& s,
                        ConvertReport& report) {
    stream::Writer& writer = out.writer;
    std::vector<std::int64_t> imu_stamps;
    for (const auto& m : s.imu)
        imu_stamps.push_back(m.stamp_ns);
    const auto& ticks = plan.ticks;
    const auto imu_bounds = batch_bounds(imu_stamps, ticks);
    const auto gt_bounds = batch_bounds(s.gt.stamps_ns, ticks);
    const std::size_t n = ticks.size();
    for (std::size_t f = 0; f < n; ++f) {
        write_imu(writer, kTimedImu, f, ticks[f], s.imu, imu_bounds[f], imu_bounds[f + 1]);
        stream::Pose pose;
        if (!s.interpolate_gt)
            write_poses(writer, kTimedGt, f, s.gt, gt_bounds[f], gt_bounds[f + 1]);
        else if (!s.gt.empty() && interpolate(s.gt, ticks[f], pose))
            write_pose(writer, kTimedGt, f, ticks[f], pose);
        for (std::size_t i = 0; i < plan.pick.size(); ++i)
            if (plan.pick[i][f] >= 0) s.write_data(i, f, std::size_t(plan.pick[i][f]));
        frame_written(out, report, n);
    }
    if (!s.interpolate_gt) write_poses(writer, kTimedGt, n - 1, s.gt, gt_bounds[n], gt_bounds[n + 1]);
    warn_after_last_frame(imu_bounds, "IMU samples", report);
}

} // namespace slamfuse::datasets
