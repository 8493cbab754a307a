// diagnosis.json, schema slamfuse.diagnose/1 (docs/diagnose.md).
#include "diagnose/report.hpp"
#include "diagnose/run_numbers.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace slamfuse::diagnose {

using nlohmann::ordered_json;

namespace {

ordered_json number(double v) {
    return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}
double secs(std::int64_t ns) {
    return static_cast<double>(ns) * 1e-9;
}
template <class T> ordered_json optional(const std::optional<T>& v) {
    return v ? ordered_json(*v) : ordered_json(nullptr);
}

ordered_json event_json(const EventData& e) {
    return {{"frame", e.frame}, {"time", secs(e.stamp_ns)}, {"kind", e.kind}, {"message", e.message}};
}

ordered_json foi_json(const FrameOfInterest& f) {
    ordered_json reasons = ordered_json::array();
    for (const Reason& r : f.reasons)
        reasons.push_back({{"kind", r.kind},
                           {"value", number(r.value)},
                           {"limit", number(r.limit)},
                           {"detail", r.detail},
                           {"score", number(r.score)}});
    return {{"frame", f.frame}, {"time", secs(f.stamp_ns)}, {"score", number(f.score)}, {"reasons", reasons}};
}

ordered_json lag_json(const LaggedCorrelation& l) {
    return {{"lag", l.lag}, {"n", l.n}, {"pearson", number(l.pearson)}, {"spearman", number(l.spearman)}};
}

} // namespace

std::string diagnosis_json(const RunData& run, const Diagnosis& d, const Config& c, const Written& w) {
    ordered_json j;
    j["schema"] = "slamfuse.diagnose/1";
    j["source"] = run.source;
    j["dataset"] = run.dataset;
    j["sequence"] = run.sequence;
    j["algorithm"] = run.algorithm;
    j["frames"] = run.frames.size();
    j["first_frame"] = run.frames.empty() ? ordered_json(nullptr) : ordered_json(run.frames.front().frame);
    j["last_frame"] = run.frames.empty() ? ordered_json(nullptr) : ordered_json(run.frames.back().frame);
    const RunNumbers n = run_numbers(run);
    j["numbers"] = {
        {"ape_rmse_m", number(n.ape_rmse_m)},
        {"ape_frames", n.ape_frames},
        {"rpe_rmse_m", number(n.rpe_rmse_m)},
        {"rpe_frames", n.rpe_frames},
        {"path_m", number(n.path_m)},
        {"kitti_t_err_pct", n.kitti ? number(n.kitti->t_err_pct) : ordered_json(nullptr)},
        {"kitti_r_err_deg_per_100m", n.kitti ? number(n.kitti->r_err_deg_per_100m) : ordered_json(nullptr)},
        {"kitti_segments", n.kitti ? ordered_json(n.kitti->segments) : ordered_json(nullptr)},
        {"fps", number(n.timing.fps)},
        {"mean_compute_ms", number(n.timing.mean_ms)},
        {"peak_rss_mb", optional(n.peak_rss_mb)},
        {"tracking_lost_events", n.lost_events}};
    j["config"] = {{"ape", optional(c.ape)},
                   {"rpe", optional(c.rpe)},
                   {"time_s", optional(c.time_s)},
                   {"jump", optional(c.jump)},
                   {"window", c.window},
                   {"spike",
                    {{"baseline", c.spike_baseline},
                     {"min_history", c.spike_min_history},
                     {"k", c.spike_k},
                     {"rel_floor", c.spike_rel_floor},
                     {"abs_floor", c.spike_abs_floor}}},
                   {"max_lag", c.max_lag},
                   {"onset",
                    {{"before", c.onset_before},
                     {"after", c.onset_after},
                     {"threshold", c.onset_threshold},
                     {"spread_floor", c.onset_spread_floor}}}};
    j["warnings"] = run.warnings;
    for (const auto& x : w.warnings)
        j["warnings"].push_back(x);
    j["fault"] = run.fault.empty() ? ordered_json(nullptr) : ordered_json(run.fault);
    j["primary_error"] = d.primary_error.empty() ? ordered_json(nullptr) : ordered_json(d.primary_error);
    j["headline"] = d.headline;
    j["correlation_headline"] = d.correlation_headline;

    ordered_json fois = ordered_json::array();
    for (const FrameOfInterest& f : d.frames)
        fois.push_back(foi_json(f));
    j["frames_of_interest"] = fois;

    ordered_json windows = ordered_json::array();
    for (std::size_t i = 0; i < d.windows.size(); ++i) {
        const Window& x = d.windows[i];
        ordered_json frames = ordered_json::array(), events = ordered_json::array(),
                     changes = ordered_json::array(), thumbs = ordered_json::array();
        for (const FrameOfInterest& f : x.frames)
            frames.push_back(f.frame);
        for (const EventData& e : x.events)
            events.push_back(event_json(e));
        for (const MetricChange& m : x.changes)
            changes.push_back({{"metric", m.metric},
                               {"baseline_mean", number(m.baseline_mean)},
                               {"baseline_std", number(m.baseline_std)},
                               {"before_mean", number(m.before_mean)},
                               {"during_mean", number(m.during_mean)},
                               {"change", number(m.change)},
                               {"relative", number(m.relative)},
                               {"z", number(m.z)},
                               {"before_z", number(m.before_z)},
                               {"onset_before_mean", number(m.onset_before_mean)},
                               {"onset_after_mean", number(m.onset_after_mean)},
                               {"onset_spread", number(m.onset_spread)},
                               {"onset_z", number(m.onset_z)},
                               {"moved", optional(m.moved)},
                               {"suspect_target", m.suspect_target}});
        ordered_json causes = ordered_json::array(), suspects = ordered_json::array();
        for (const Suspect& s : x.suspects)
            suspects.push_back({{"kind", s.kind}, {"description", s.description}, {"first_frame", s.first}});
        for (const Cause& cause : x.causes)
            causes.push_back({{"kind", cause.kind},
                              {"name", cause.name},
                              {"frame", cause.frame},
                              {"onset_z", number(cause.onset_z)},
                              {"text", cause.text}});
        for (const ThumbFile& t : w.thumbs)
            if (t.window == i)
                thumbs.push_back({{"frame", t.frame}, {"path", t.path}, {"failure_point", t.failure_point}});
        windows.push_back({{"rank", i + 1},
                           {"first_frame", x.first},
                           {"last_frame", x.last},
                           {"start_time", secs(x.first_stamp_ns)},
                           {"end_time", secs(x.last_stamp_ns)},
                           {"score", number(x.score)},
                           {"top_frame", x.frames.front().frame},
                           {"peak_frame", optional(x.peak_frame)},
                           {"peak_error", number(x.peak_error)},
                           {"frames_of_interest", frames},
                           {"events", events},
                           {"perturbations", x.perturbations},
                           {"onset_frame", x.onset},
                           {"lost_first", optional(x.lost_first)},
                           {"lost_last", optional(x.lost_last)},
                           {"headline", x.headline},
                           {"suspects", suspects},
                           {"causes", causes},
                           {"metrics", changes},
                           {"restart", {{"replay", x.replay}, {"pipeline", x.pipeline}}},
                           {"thumbnails", thumbs}});
    }
    j["windows"] = windows;

    ordered_json corr = ordered_json::array();
    for (const MetricCorrelation& m : d.correlations) {
        ordered_json lags = ordered_json::array();
        for (const LaggedCorrelation& l : m.lags)
            lags.push_back(lag_json(l));
        corr.push_back(
            {{"error", m.error}, {"metric", m.metric}, {"best", lag_json(m.best)}, {"lags", lags}});
    }
    j["correlations"] = corr;
    j["most_correlated"] = {{"inputs", d.ranked_inputs}, {"perturbations", d.ranked_perturbations}};
    ordered_json events = ordered_json::array();
    for (const EventData& e : run.events)
        events.push_back(event_json(e));
    j["events"] = events;
    ordered_json plots = ordered_json::object();
    for (const Plot& p : w.plots)
        plots[p.name] = {
            {"png", "plots/" + p.name + ".png"}, {"svg", "plots/" + p.name + ".svg"}, {"title", p.title}};
    j["plots"] = plots;
    j["report"] = "report.html";
    return j.dump(2) + "\n";
}

} // namespace slamfuse::diagnose
