// Windows around the frames of interest (and the lost runs they begin), merged where they overlap.
#include "diagnose/diagnose.hpp"

#include <algorithm>
#include <cmath>
#include <set>

namespace slamfuse::diagnose {

std::vector<Window> make_windows(const RunData& run, const std::vector<FrameOfInterest>& frames,
                                 const Config& c) {
    if (frames.empty()) return {};
    std::uint64_t lo = frames.front().frame, hi = frames.front().frame;
    if (!run.frames.empty()) {
        lo = std::min(lo, run.frames.front().frame);
        hi = std::max(hi, run.frames.back().frame);
    }
    for (const FrameOfInterest& f : frames) {
        lo = std::min(lo, f.frame);
        hi = std::max(hi, f.frame);
    }
    std::vector<FrameOfInterest> by_frame = frames;
    std::sort(by_frame.begin(), by_frame.end(),
              [](const auto& a, const auto& b) { return a.frame < b.frame; });
    const auto runs = lost_runs(run);
    std::vector<Window> windows;
    for (const FrameOfInterest& f : by_frame) {
        // A lost frame's window reaches past the end of its run of lost frames: the failure lasts until
        // tracking is back, and its frames must not count as the baseline outside every window.
        std::uint64_t end = f.frame;
        for (const auto& [run_first, run_last] : runs)
            if (run_first <= f.frame && f.frame <= run_last) end = run_last;
        const std::uint64_t first = f.frame - std::min<std::uint64_t>(f.frame - lo, c.window);
        const std::uint64_t last = end + std::min<std::uint64_t>(hi - end, c.window);
        if (windows.empty() || first > windows.back().last + 1) {
            Window w;
            w.first = first;
            w.last = last;
            windows.push_back(std::move(w));
        }
        Window& w = windows.back();
        w.last = std::max(w.last, last);
        w.frames.push_back(f);
        w.score = std::max(w.score, f.score);
    }
    for (Window& w : windows) {
        std::stable_sort(w.frames.begin(), w.frames.end(),
                         [](const auto& a, const auto& b) { return a.score > b.score; });
        std::set<std::string> perturbations;
        bool stamped = false;
        for (const FrameData& f : run.frames) {
            if (f.frame < w.first || f.frame > w.last) continue;
            if (!stamped) w.first_stamp_ns = f.stamp_ns;
            stamped = true;
            w.last_stamp_ns = f.stamp_ns;
            const double e = std::isfinite(f.ape) ? f.ape : f.rpe;
            if (std::isfinite(e) && (!std::isfinite(w.peak_error) || e > w.peak_error)) {
                w.peak_error = e;
                w.peak_frame = f.frame;
            }
            if (!f.perturbation.empty()) perturbations.insert(f.perturbation);
        }
        if (!stamped) w.first_stamp_ns = w.last_stamp_ns = w.frames.front().stamp_ns;
        w.perturbations.assign(perturbations.begin(), perturbations.end());
        for (const EventData& e : run.events)
            if (e.frame >= w.first && e.frame <= w.last) w.events.push_back(e);
        w.changes = metric_changes(run, windows, w, c.window);
        onset_changes(run, w, c);
        restart_commands(run, w);
    }
    std::stable_sort(windows.begin(), windows.end(),
                     [](const Window& a, const Window& b) { return a.score > b.score; });
    return windows;
}

} // namespace slamfuse::diagnose
