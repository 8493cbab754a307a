#include "eval/summary.hpp"

#include <algorithm>
#include <cmath>

namespace slamfuse::eval {

std::vector<FrameRow> frame_rows(const TrajectoryResult& r, const geometry::Trajectory& est,
                                 const std::vector<std::uint64_t>& frame_ids) {
    std::vector<FrameRow> rows(est.size());
    for (std::size_t i = 0; i < est.size(); ++i) {
        rows[i].frame = frame_ids.empty() ? i : frame_ids[i];
        if (est.has_stamps()) rows[i].stamp_ns = est.stamps_ns[i];
    }
    const Matched& m = r.matched;
    for (std::size_t k = 0; k < m.size(); ++k)
        rows[m.est_index[k]].ape = r.ape.trans[k];
    for (std::size_t p = 0; p < r.rpe_pairs.size(); ++p)
        rows[m.est_index[r.rpe_pairs[p].second]].rpe = r.rpe.trans[p];
    return rows;
}

TimingSummary timing_summary(const std::vector<double>& ms) {
    TimingSummary t;
    t.frames = ms.size();
    if (ms.empty()) return t;
    const Statistics s = statistics(ms);
    t.mean_ms = s.mean;
    t.median_ms = s.median;
    t.max_ms = s.max;
    t.p95_ms = percentile(ms, 95);
    t.total_s = s.mean * static_cast<double>(s.n) / 1000.0;
    t.fps = t.total_s > 0 ? static_cast<double>(s.n) / t.total_s : kNaN;
    return t;
}

namespace {

bool is_failure_event(const std::string& kind) {
    return kind == "crashed" || kind == "tracking-lost" || kind == "timeout" || kind == "error";
}

} // namespace

FailureResult detect_failure(const std::vector<FrameRow>& rows, const std::vector<geometry::Pose3>& est,
                             const std::vector<EventSeen>& events, const FailureCriteria& c) {
    // An algorithm that did not start (slam-run's event) failed whatever the criteria, at no frame.
    for (const EventSeen& e : events)
        if (e.message.rfind("did not start", 0) == 0) return {true, e.message, std::nullopt};
    // Each criterion gives its first failing frame; the earliest wins (ties: the order checked here).
    FailureResult best;
    const auto consider = [&](std::uint64_t frame, const std::string& reason) {
        if (!best.failed || frame < *best.first_frame) best = {true, reason, frame};
    };
    for (const FrameRow& row : rows) {
        char buf[160];
        if (c.ape && row.ape > *c.ape) {
            std::snprintf(buf, sizeof buf, "ape %.4g m > --fail-ape %.4g m at frame %llu", row.ape, *c.ape,
                          static_cast<unsigned long long>(row.frame));
            consider(row.frame, buf);
            break;
        }
    }
    for (const FrameRow& row : rows)
        if (c.rpe && row.rpe > *c.rpe) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "rpe %.4g m > --fail-rpe %.4g m at frame %llu", row.rpe, *c.rpe,
                          static_cast<unsigned long long>(row.frame));
            consider(row.frame, buf);
            break;
        }
    for (const FrameRow& row : rows)
        if (c.time_s && row.compute_ms > *c.time_s * 1000.0) {
            char buf[160];
            std::snprintf(buf, sizeof buf, "compute time %.4g s > --fail-time %.4g s at frame %llu",
                          row.compute_ms / 1000.0, *c.time_s, static_cast<unsigned long long>(row.frame));
            consider(row.frame, buf);
            break;
        }
    if (c.stuck && *c.stuck > 0 && est.size() == rows.size()) {
        std::size_t run = 1; // poses in the current unchanged run
        for (std::size_t i = 1; i < est.size(); ++i) {
            const bool same =
                (est[i].translation() - est[i - 1].translation()).norm() < 1e-6 &&
                geometry::rotation_angle(est[i - 1].linear().transpose() * est[i].linear()) < 1e-6;
            run = same ? run + 1 : 1;
            if (run >= *c.stuck && run > 1) {
                const std::uint64_t first = rows[i + 1 - run].frame;
                consider(first, "pose unchanged for " + std::to_string(run) + " frames from frame " +
                                    std::to_string(first) + " (--fail-stuck " + std::to_string(*c.stuck) +
                                    ")");
                break;
            }
        }
    }
    if (c.events)
        for (const EventSeen& e : events)
            if (is_failure_event(e.kind)) {
                consider(e.frame, "event " + e.kind + " at frame " + std::to_string(e.frame) +
                                      (e.message.empty() ? "" : ": " + e.message));
                break;
            }
    return best;
}

} // namespace slamfuse::eval
