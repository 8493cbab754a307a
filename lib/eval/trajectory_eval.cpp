#include "eval/trajectory_eval.hpp"

#include "geometry/trajectory_io.hpp"

#include <cstdio>
#include <stdexcept>

namespace slamfuse::eval {

TrajectoryResult evaluate_trajectory(const geometry::Trajectory& gt_all, const geometry::Trajectory& est,
                                     const TrajectoryConfig& config) {
    TrajectoryResult r;
    const geometry::Trajectory gt = within(gt_all, config.window);
    r.association = (!gt.has_stamps() && !est.has_stamps()) ? Association::Index : config.associate.method;
    r.matched = associate(gt, est, config.associate, config.t_offset_ns);
    Matched& m = r.matched;
    if (m.size() == 0) {
        const auto span = [](const geometry::Trajectory& t) {
            return t.has_stamps() ? " [" + geometry::format_seconds(t.stamps_ns.front()) + ", " +
                                        geometry::format_seconds(t.stamps_ns.back()) + "] s"
                                  : std::string();
        };
        throw std::runtime_error("no pose pairs within --max-dt " + std::to_string(config.associate.max_dt) +
                                 " s: ground truth" + span(gt) + ", estimate" + span(est) +
                                 " (no overlap in time, or a clock offset)");
    }
    if (m.size() < est.size() / 2)
        r.warnings.push_back("only " + std::to_string(m.size()) + " of " + std::to_string(est.size()) +
                             " estimates have a ground-truth pose within --max-dt");
    r.alignment_method = config.align.method;
    r.alignment = alignment(m.gt, m.est, config.align);
    r.alignment_spread = alignment_spread(m.gt, m.est, config.align);
    r.alignment_degenerate = r.alignment_spread < kDegenerateSpread;
    if (r.alignment_degenerate) {
        char buf[256];
        std::snprintf(buf, sizeof buf,
                      "nearly collinear path (spread %.3g < %.3g): the %s alignment's rotation about the "
                      "path axis is undetermined and APE rotation is not meaningful; use --align origin",
                      r.alignment_spread, kDegenerateSpread, to_string(config.align.method).c_str());
        r.warnings.push_back(buf);
    }
    const Matched as_estimated = config.subtrajectory ? m : Matched{};
    for (auto& P : m.est)
        P = geometry::apply(r.alignment, P);
    if (config.plane) {
        project(m.gt, *config.plane);
        project(m.est, *config.plane);
    }

    r.ape = absolute_errors(m.gt, m.est);
    r.ape_trans = statistics(r.ape.trans);
    r.ape_rot = statistics(r.ape.rot_deg);
    r.ape_full = statistics(r.ape.full);

    if (m.size() < 2) throw std::runtime_error("too few pairs for RPE: " + std::to_string(m.size()));
    r.rpe_pairs = rpe_pairs(m.est, m.stamp_ns, config.rpe);
    if (r.rpe_pairs.empty())
        r.warnings.push_back("no RPE pair for --rpe-delta " + std::to_string(config.rpe.delta) + " " +
                             to_string(config.rpe.unit));
    r.rpe = relative_errors(m.gt, m.est, r.rpe_pairs);
    r.rpe_trans = statistics(r.rpe.trans);
    r.rpe_rot = statistics(r.rpe.rot_deg);

    if (config.kitti) {
        r.kitti_segments = kitti_segments(m.gt, m.est);
        r.kitti = kitti_summary(r.kitti_segments);
        if (r.kitti->segments == 0)
            r.warnings.push_back("no KITTI segment: the ground-truth path is shorter than 100 m");
    }
    if (config.subtrajectory) {
        const std::vector<double> d = gt.distances();
        r.subtrajectory = subtrajectory_errors(as_estimated.gt, as_estimated.est, d.empty() ? 0 : d.back(),
                                               r.alignment.scale, *config.subtrajectory);
        for (const auto& l : r.subtrajectory->lengths)
            if (l.pairs == 0)
                r.warnings.push_back("no sub-trajectory of " + std::to_string(l.length) +
                                     " m (fewer than 2 pairs within 20 %)");
    }
    return r;
}

} // namespace slamfuse::eval
