#include "diagnose/run_numbers.hpp"

#include "eval/stats.hpp"
#include "geometry/se3.hpp"

#include <cmath>

namespace slamfuse::diagnose {

namespace {

/// eval::statistics' RMSE over the finite values of `value`; n = how many.
double rmse(const std::vector<FrameData>& frames, double FrameData::*value, std::size_t& n) {
    std::vector<double> finite;
    for (const FrameData& f : frames)
        if (std::isfinite(f.*value)) finite.push_back(f.*value);
    n = finite.size();
    return n ? eval::statistics(finite).rmse : kNaN;
}

geometry::Pose3 pose_of(const std::array<double, 3>& t, const std::array<double, 4>& q) {
    return geometry::make_pose({t[0], t[1], t[2]}, Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized());
}

} // namespace

RunNumbers run_numbers(const RunData& run) {
    RunNumbers n;
    n.frames = run.frames.size();
    n.ape_rmse_m = rmse(run.frames, &FrameData::ape, n.ape_frames);
    n.rpe_rmse_m = rmse(run.frames, &FrameData::rpe, n.rpe_frames);

    std::vector<geometry::Pose3> gt, est;
    for (const FrameData& f : run.frames)
        if (f.gt && f.gt_q && f.est && f.est_q) {
            gt.push_back(pose_of(*f.gt, *f.gt_q));
            est.push_back(pose_of(*f.est, *f.est_q));
        }
    if (!gt.empty()) {
        n.path_m = 0;
        for (std::size_t i = 1; i < gt.size(); ++i)
            n.path_m += (gt[i].translation() - gt[i - 1].translation()).norm();
    }
    const eval::KittiOptions kitti;
    if (!gt.empty() && n.path_m >= kitti.lengths.front())
        n.kitti = eval::kitti_segment_errors(gt, est, kitti);

    std::vector<double> ms;
    for (const FrameData& f : run.frames)
        if (std::isfinite(f.compute_ms)) ms.push_back(f.compute_ms);
    n.timing = eval::timing_summary(ms);
    n.peak_rss_mb = run.peak_rss_mb;
    for (const EventData& e : run.events)
        n.lost_events += e.kind == "tracking-lost";
    return n;
}

} // namespace slamfuse::diagnose
