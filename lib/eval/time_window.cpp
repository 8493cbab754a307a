#include "eval/time_window.hpp"

#include "geometry/trajectory_io.hpp"

#include <stdexcept>

namespace slamfuse::eval {

geometry::Trajectory within(const geometry::Trajectory& t, const TimeWindow& w) {
    if (!w.active()) return t;
    if (w.start_ns && w.end_ns && *w.start_ns > *w.end_ns)
        throw std::invalid_argument("--t-start " + geometry::format_seconds(*w.start_ns) +
                                    " is after --t-end " + geometry::format_seconds(*w.end_ns));
    if (!t.has_stamps())
        throw std::runtime_error(t.source + " has no timestamps: --t-start/--t-end need them");
    geometry::Trajectory out;
    out.source = t.source;
    for (std::size_t i = 0; i < t.size(); ++i) {
        const std::int64_t s = t.stamps_ns[i];
        if ((w.start_ns && s < *w.start_ns) || (w.end_ns && s > *w.end_ns)) continue;
        out.stamps_ns.push_back(s);
        out.poses.push_back(t.poses[i]);
        if (!t.lines.empty()) out.lines.push_back(t.lines[i]);
    }
    if (out.empty())
        throw std::runtime_error("no ground-truth pose within --t-start/--t-end: ground truth [" +
                                 geometry::format_seconds(t.stamps_ns.front()) + ", " +
                                 geometry::format_seconds(t.stamps_ns.back()) + "] s");
    return out;
}

} // namespace slamfuse::eval
