#include "datasets/common/timed_frames.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/stereo_frames.hpp"
#include "datasets/common/text.hpp"
#include "datasets/common/timed_files.hpp"
#include "geometry/se3.hpp"

#include <algorithm>
#include <numeric>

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

stream::SensorInfo lidar_sensor(const std::string& name, double rate_hz,
                                const std::vector<stream::Point>& first_scan) {
    stream::SensorInfo s;
    s.id = kTimedLidar;
    s.kind = stream::SensorKind::Lidar;
    s.name = name;
    s.rate_hz = rate_hz;
    for (const auto& p : first_scan)
        s.beams = std::max<std::uint32_t>(s.beams, p.ring + 1u);
    return s;
}

double rate_of(const std::vector<std::int64_t>& stamps) {
    if (stamps.size() < 2 || stamps.back() == stamps.front()) return 0;
    return double(stamps.size() - 1) / geometry::to_seconds(stamps.back() - stamps.front());
}

FramePlan plan_frames(const std::vector<std::vector<std::int64_t>>& data, double sync_hz,
                      const std::string& source, ConvertReport& report) {
    FramePlan plan;
    plan.pick.resize(data.size());
    if (sync_hz > 0) {
        const auto step = std::int64_t(1e9 / sync_hz + 0.5);
        std::int64_t start = data[0].front(), end = data[0].back();
        for (const auto& s : data)
            start = std::max(start, s.front()), end = std::min(end, s.back());
        std::vector<std::int64_t> ticks;
        for (std::int64_t t = start; t <= end; t += step)
            ticks.push_back(t);
        std::vector<std::vector<long>> pick(data.size());
        for (std::size_t i = 0; i < data.size(); ++i)
            pick[i] = nearest_within(data[i], ticks, step / 2);
        for (std::size_t k = 0; k < ticks.size(); ++k) {
            bool any = false;
            for (const auto& p : pick)
                any = any || p[k] >= 0;
            if (!any) continue;
            plan.ticks.push_back(ticks[k]);
            for (std::size_t i = 0; i < data.size(); ++i)
                plan.pick[i].push_back(pick[i][k]);
        }
        if (plan.ticks.size() < ticks.size())
            report.warnings.push_back(std::to_string(ticks.size() - plan.ticks.size()) +
                                      " frames at --sync-hz have no message within half a period; left out");
        plan.rate_hz = sync_hz;
    } else {
        plan.ticks = data[0];
        plan.pick[0].resize(plan.ticks.size());
        std::iota(plan.pick[0].begin(), plan.pick[0].end(), 0L);
        plan.rate_hz = rate_of(plan.ticks);
        const auto half = plan.rate_hz > 0 ? std::int64_t(0.5e9 / plan.rate_hz) : std::int64_t(50'000'000);
        for (std::size_t i = 1; i < data.size(); ++i)
            plan.pick[i] = nearest_within(data[i], plan.ticks, half);
    }
    if (plan.ticks.empty())
        throw DatasetError(source + ": the data sensors do not overlap in time; no frame to write");
    return plan;
}

void write_timed_frames(stream::Writer& writer, const FramePlan& plan, const TimedFrames& s,
                        ConvertReport& report) {
    std::vector<std::int64_t> imu_stamps;
    for (const auto& m : s.imu)
        imu_stamps.push_back(m.stamp_ns);
    const auto& ticks = plan.ticks;
    const auto imu_bounds = batch_bounds(imu_stamps, ticks);
    const auto gt_bounds = batch_bounds(s.gt.stamps_ns, ticks);
    const std::size_t n = ticks.size();
    for (std::size_t f = 0; f < n; ++f) {
        write_imu(writer, s.imu_sensor, f, ticks[f], s.imu, imu_bounds[f], imu_bounds[f + 1]);
        stream::Pose pose;
        if (!s.interpolate_gt)
            write_poses(writer, s.gt_sensor, f, s.gt, gt_bounds[f], gt_bounds[f + 1]);
        else if (!s.gt.empty() && interpolate(s.gt, ticks[f], pose))
            write_pose(writer, s.gt_sensor, f, ticks[f], pose);
        for (std::size_t i = 0; i < plan.pick.size(); ++i)
            if (plan.pick[i][f] >= 0) s.write_data(i, f, std::size_t(plan.pick[i][f]));
        ++report.frames;
    }
    if (!s.interpolate_gt) write_poses(writer, s.gt_sensor, n - 1, s.gt, gt_bounds[n], gt_bounds[n + 1]);
    warn_imu_after_last_frame(imu_bounds, report);
}

} // namespace slamfuse::datasets
