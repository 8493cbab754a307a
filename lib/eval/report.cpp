// JSON, table and CSV output of a Summary.
#include "eval/summary.hpp"
#include "geometry/trajectory_io.hpp"
#include "stream/output_file.hpp"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace slamfuse::eval {

using nlohmann::ordered_json;

namespace {

ordered_json number(double v) {
    return std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr);
}

ordered_json stats_json(const Statistics& s) {
    return {{"rmse", number(s.rmse)},     {"mean", number(s.mean)},
            {"median", number(s.median)}, {"std", number(s.std)},
            {"min", number(s.min)},       {"max", number(s.max)},
            {"sse", number(s.sse)},       {"n", s.n}};
}

ordered_json kitti_json(const KittiResult& k) {
    ordered_json per = ordered_json::array();
    for (const auto& l : k.per_length)
        per.push_back({{"length_m", l.length},
                       {"segments", l.segments},
                       {"t_err_pct", number(l.t_err_pct)},
                       {"r_err_deg_per_100m", number(l.r_err_deg_per_100m)}});
    ordered_json speed = ordered_json::array();
    for (const auto& v : k.per_speed)
        speed.push_back({{"speed_mps", v.speed_mps},
                         {"segments", v.segments},
                         {"t_err_pct", number(v.t_err_pct)},
                         {"r_err_deg_per_100m", number(v.r_err_deg_per_100m)}});
    return {{"segments", k.segments},
            {"t_err_pct", number(k.t_err_pct)},
            {"r_err_deg_per_100m", number(k.r_err_deg_per_100m)},
            {"per_length", per},
            {"per_speed", speed}};
}

ordered_json trajectory_json(const TrajectoryResult& r, ordered_json& j) {
    j["pairs"] = r.matched.size();
    j["association"] = to_string(r.association);
    ordered_json rot = ordered_json::array();
    for (int i = 0; i < 3; ++i)
        rot.push_back({r.alignment.rotation(i, 0), r.alignment.rotation(i, 1), r.alignment.rotation(i, 2)});
    j["alignment"] = {
        {"method", to_string(r.alignment_method)},
        {"scale", r.alignment.scale},
        {"rotation", rot},
        {"translation",
         {r.alignment.translation.x(), r.alignment.translation.y(), r.alignment.translation.z()}},
        {"spread", number(r.alignment_spread)},
        {"degenerate", r.alignment_degenerate}};
    j["ape"] = {{"trans", stats_json(r.ape_trans)},
                {"rot_deg", stats_json(r.ape_rot)},
                {"full", stats_json(r.ape_full)}};
    j["rpe"] = {{"pairs", r.rpe_pairs.size()},
                {"trans", stats_json(r.rpe_trans)},
                {"rot_deg", stats_json(r.rpe_rot)}};
    if (r.kitti) j["kitti"] = kitti_json(*r.kitti);
    if (r.subtrajectory) {
        ordered_json lengths = ordered_json::array();
        for (const auto& l : r.subtrajectory->lengths)
            lengths.push_back({{"length_m", l.length},
                               {"pairs", l.pairs},
                               {"trans", stats_json(l.trans)},
                               {"trans_pct", stats_json(l.trans_pct)},
                               {"rot_deg", stats_json(l.rot_deg)},
                               {"yaw_deg", stats_json(l.yaw_deg)},
                               {"gravity_deg", stats_json(l.gravity_deg)},
                               {"rot_deg_per_m", stats_json(l.rot_deg_per_m)}});
        j["subtrajectory"] = {{"path_length_m", r.subtrajectory->path_length},
                              {"scale", r.subtrajectory->scale},
                              {"lengths", lengths}};
    }
    return j;
}

ordered_json settings_json(const TrajectoryConfig& c) {
    const auto stamp = [](const std::optional<std::int64_t>& ns) {
        return ns ? ordered_json(geometry::format_seconds(*ns)) : ordered_json(nullptr);
    };
    ordered_json sub = nullptr;
    if (c.subtrajectory) {
        sub = {{"fractions", c.subtrajectory->fractions}, {"lengths_m", c.subtrajectory->lengths_m}};
        if (!c.subtrajectory->lengths_m.empty()) sub["fractions"] = ordered_json::array();
    }
    return {
        {"association", to_string(c.associate.method)},
        {"max_dt", c.associate.max_dt},
        {"t_offset", static_cast<double>(c.t_offset_ns) / 1e9},
        {"t_start", stamp(c.window.start_ns)},
        {"t_end", stamp(c.window.end_ns)},
        {"alignment", to_string(c.align.method)},
        {"align_first", c.align.first_n > 0 ? ordered_json(c.align.first_n) : ordered_json(nullptr)},
        {"plane", c.plane ? ordered_json(to_string(*c.plane)) : ordered_json(nullptr)},
        {"rpe", {{"delta", c.rpe.delta}, {"unit", to_string(c.rpe.unit)}, {"all_pairs", c.rpe.all_pairs}}},
        {"kitti", c.kitti},
        {"subtrajectory", sub}};
}

std::string fmt(double v, const char* f = "%.6f") {
    if (!std::isfinite(v)) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, f, v);
    return buf;
}

void stats_row(std::ostringstream& o, const std::string& name, const Statistics& s) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "%-22s %10s %10s %10s %10s %10s %10s %7zu\n", name.c_str(),
                  fmt(s.rmse).c_str(), fmt(s.mean).c_str(), fmt(s.median).c_str(), fmt(s.std).c_str(),
                  fmt(s.min).c_str(), fmt(s.max).c_str(), s.n);
    o << buf;
}

/// The per-pair series: APE at each pair's time, RPE at the time of each RPE pair's second pose (seconds
/// since the first pair; the pair index without stamps).
ordered_json errors_json(const TrajectoryResult& r) {
    const std::vector<double> time = pair_times(r.matched);
    ordered_json t = ordered_json::array(), ape = ordered_json::array(), rpe_t = ordered_json::array(),
                 rpe = ordered_json::array();
    for (std::size_t i = 0; i < time.size() && i < r.ape.trans.size(); ++i) {
        t.push_back(time[i]);
        ape.push_back(number(r.ape.trans[i]));
    }
    for (std::size_t k = 0; k < r.rpe_pairs.size() && k < r.rpe.trans.size(); ++k) {
        rpe_t.push_back(time[r.rpe_pairs[k].second]);
        rpe.push_back(number(r.rpe.trans[k]));
    }
    return {{"time_s", t}, {"ape_trans_m", ape}, {"rpe_time_s", rpe_t}, {"rpe_trans_m", rpe}};
}

void kitti_table(std::ostringstream& o, const KittiResult& k) {
    o << "\nKITTI segments " << k.segments << ": t_err " << fmt(k.t_err_pct, "%.4f") << " %, r_err "
      << fmt(k.r_err_deg_per_100m, "%.4f") << " deg/100m\n";
    for (const auto& l : k.per_length)
        o << "  " << fmt(l.length, "%4.0f") << " m  " << l.segments << " segments  t "
          << fmt(l.t_err_pct, "%.4f") << " %  r " << fmt(l.r_err_deg_per_100m, "%.4f") << " deg/100m\n";
    for (const auto& v : k.per_speed)
        if (v.segments >= 3)
            o << "  " << fmt(v.speed_mps, "%4.0f") << " m/s  " << v.segments << " segments  t "
              << fmt(v.t_err_pct, "%.4f") << " %  r " << fmt(v.r_err_deg_per_100m, "%.4f") << " deg/100m\n";
}

void trajectory_table(std::ostringstream& o, const TrajectoryResult& r) {
    o << "pairs         " << r.matched.size() << " (" << to_string(r.association) << ")\n";
    o << "alignment     " << to_string(r.alignment_method) << ", scale " << fmt(r.alignment.scale, "%.6g")
      << (r.alignment_degenerate ? " (DEGENERATE: nearly collinear path, APE rotation meaningless)" : "")
      << "\n\n";
    char head[256];
    std::snprintf(head, sizeof head, "%-22s %10s %10s %10s %10s %10s %10s %7s\n", "metric", "rmse", "mean",
                  "median", "std", "min", "max", "n");
    o << head;
    stats_row(o, "APE trans (m)", r.ape_trans);
    stats_row(o, "APE rot (deg)", r.ape_rot);
    stats_row(o, "RPE trans (m)", r.rpe_trans);
    stats_row(o, "RPE rot (deg)", r.rpe_rot);
    if (r.subtrajectory)
        for (const auto& l : r.subtrajectory->lengths) {
            const std::string at = " @" + fmt(l.length, "%.2f") + "m";
            stats_row(o, "sub trans (m)" + at, l.trans);
            stats_row(o, "sub yaw (deg)" + at, l.yaw_deg);
        }
    if (r.kitti) kitti_table(o, *r.kitti);
}

} // namespace

std::string to_json(const Summary& s) {
    ordered_json j;
    j["schema"] = "slamfuse.eval/1";
    j["mode"] = s.mode;
    if (!s.provenance.tool.empty())
        j["tool"] = {{"name", s.provenance.tool}, {"version", s.provenance.version}};
    if (!s.provenance.inputs.empty()) {
        ordered_json inputs = ordered_json::array();
        for (const InputFile& f : s.provenance.inputs)
            inputs.push_back({{"role", f.role}, {"path", f.path}, {"sha256", f.sha256}, {"bytes", f.bytes}});
        j["inputs"] = inputs;
    }
    if (!s.gt_source.empty()) j["gt"] = s.gt_source;
    if (!s.est_source.empty()) j["est"] = s.est_source;
    if (s.settings) {
        j["settings"] = settings_json(*s.settings);
        if (!s.provenance.associate_requested.empty())
            j["settings"]["association_requested"] = s.provenance.associate_requested;
    }
    if (s.trajectory) trajectory_json(*s.trajectory, j);
    if (s.trajectory && s.keep_errors) j["errors"] = errors_json(*s.trajectory);
    if (!s.sequences.empty()) {
        ordered_json seqs = ordered_json::array();
        for (const SequenceSummary& q : s.sequences) {
            ordered_json one = {{"gt", q.gt_source}, {"est", q.est_source}};
            seqs.push_back(trajectory_json(q.trajectory, one));
        }
        j["sequences"] = seqs;
    }
    if (s.kitti_all) j["kitti"] = kitti_json(*s.kitti_all);
    if (s.timing)
        j["timing"] = {{"frames", s.timing->frames},
                       {"compute_ms",
                        {{"mean", number(s.timing->mean_ms)},
                         {"median", number(s.timing->median_ms)},
                         {"p95", number(s.timing->p95_ms)},
                         {"max", number(s.timing->max_ms)}}},
                       {"fps", number(s.timing->fps)},
                       {"total_s", number(s.timing->total_s)}};
    if (s.timing)
        for (const auto& [key, m] :
             {std::pair{"cpu_ms", s.timing->cpu}, std::pair{"transport_ms", s.timing->transport}})
            if (std::isfinite(m.median))
                j["timing"][key] = {{"median", number(m.median)}, {"p95", number(m.p95)}};
    if (s.peak_rss_mb) j["memory"] = {{"peak_rss_mb", number(*s.peak_rss_mb)}};
    for (const auto& [key, metrics] : {std::pair{"input_metrics", &s.input_metrics},
                                       std::pair{"perturbed_input_metrics", &s.perturbed_input_metrics}}) {
        if (metrics->empty()) continue;
        ordered_json im = ordered_json::object();
        for (const auto& [name, st] : *metrics)
            im[name] = stats_json(st);
        j[key] = im;
    }
    if (!s.events.empty()) {
        ordered_json ev = ordered_json::array();
        for (const auto& e : s.events)
            ev.push_back({{"frame", e.frame},
                          {"time", geometry::format_seconds(e.stamp_ns)},
                          {"kind", e.kind},
                          {"message", e.message}});
        j["events"] = ev;
    }
    j["failure"] = {{"failed", s.failure.failed},
                    {"reason", s.failure.reason},
                    {"first_frame",
                     s.failure.first_frame ? ordered_json(*s.failure.first_frame) : ordered_json(nullptr)}};
    if (s.stream) {
        ordered_json st = {{"records", s.stream->records},       {"complete", s.stream->complete},
                           {"by_type", s.stream->by_type},       {"sensors", s.stream->sensors},
                           {"dataset", s.stream->dataset},       {"sequence", s.stream->sequence},
                           {"algorithms", s.stream->algorithms}, {"perturbations", s.stream->perturbations}};
        j["stream"] = st;
    }
    j["warnings"] = s.warnings;
    return j.dump(2) + "\n";
}

std::string to_table(const Summary& s) {
    std::ostringstream o;
    if (!s.gt_source.empty()) o << "ground truth  " << s.gt_source << "\n";
    if (!s.est_source.empty()) o << "estimate      " << s.est_source << "\n";
    if (s.trajectory) trajectory_table(o, *s.trajectory);
    for (const SequenceSummary& q : s.sequences) {
        o << "\nground truth  " << q.gt_source << "\nestimate      " << q.est_source << "\n";
        trajectory_table(o, q.trajectory);
    }
    if (s.kitti_all) {
        o << "\nall " << s.sequences.size() << " sequences:";
        kitti_table(o, *s.kitti_all);
    }
    if (s.timing)
        o << "\ncompute       " << s.timing->frames << " frames, mean " << fmt(s.timing->mean_ms, "%.3f")
          << " ms, median " << fmt(s.timing->median_ms, "%.3f") << " ms, p95 "
          << fmt(s.timing->p95_ms, "%.3f") << " ms, max " << fmt(s.timing->max_ms, "%.3f") << " ms, "
          << fmt(s.timing->fps, "%.1f") << " frames/s, total " << fmt(s.timing->total_s, "%.3f") << " s\n";
    if (s.timing)
        for (const auto& [label, m] :
             {std::pair{"cpu           ", s.timing->cpu}, std::pair{"transport     ", s.timing->transport}})
            if (std::isfinite(m.median))
                o << label << "median " << fmt(m.median, "%.3f") << " ms, p95 " << fmt(m.p95, "%.3f")
                  << " ms\n";
    if (s.peak_rss_mb) o << "memory        peak RSS " << fmt(*s.peak_rss_mb, "%.1f") << " MB\n";
    if (!s.input_metrics.empty()) {
        o << "\n";
        for (const auto& [name, st] : s.input_metrics)
            stats_row(o, "input " + name, st);
    }
    o << "\nfailure       " << (s.failure.failed ? "FAILED: " + s.failure.reason : std::string("no")) << "\n";
    return o.str();
}

void write_frames_csv(const std::string& path, const std::vector<FrameRow>& rows) {
    std::ostringstream out;
    std::set<std::string> names;
    for (const auto& r : rows)
        for (const auto& [k, v] : r.inputs)
            names.insert(k);
    const auto cell = [](double v) { return std::isfinite(v) ? fmt(v, "%.9g") : std::string(); };
    out << "time,frame,ape,rpe";
    for (const auto& n : names)
        out << ',' << n;
    out << ",perturbation,compute_ms\n";
    for (const auto& r : rows) {
        out << geometry::format_seconds(r.stamp_ns) << ',' << r.frame << ',' << cell(r.ape) << ','
            << cell(r.rpe);
        for (const auto& n : names) {
            const auto it = r.inputs.find(n);
            out << ',' << (it == r.inputs.end() ? std::string() : cell(it->second));
        }
        std::string p = r.perturbation;
        for (char& c : p)
            if (c == ',' || c == '"' || c == '\n') c = ' ';
        out << ',' << p << ',' << cell(r.compute_ms) << '\n';
    }
    stream::write_file(path, out.str()); // std::system_error, a std::runtime_error
}

} // namespace slamfuse::eval
