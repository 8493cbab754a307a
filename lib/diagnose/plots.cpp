// Plots with gnuplot: each script draws its figure twice, as PNG (pngcairo) and as SVG.
#include "diagnose/report.hpp"

#include "eval/align.hpp"
#include "geometry/se3.hpp"
#include "plot/gnuplot.hpp"
#include "plot/views.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace slamfuse::diagnose {

namespace {

namespace fs = std::filesystem;

using plot::both_terminals;
using plot::number;
using plot::quote;
using plot::run_gnuplot;

double seconds(const RunData& run, std::int64_t stamp) {
    return run.frames.empty() ? 0.0 : static_cast<double>(stamp - run.frames.front().stamp_ns) * 1e-9;
}

std::string window_shading(const RunData& run, const Diagnosis& d) {
    std::ostringstream s;
    int id = 1;
    for (const Window& w : d.windows) {
        const double a = seconds(run, w.first_stamp_ns), b = seconds(run, w.last_stamp_ns);
        const double pad = (b - a) < 1e-9 ? 0.05 : 0;
        s << "set object " << id++ << " rect from " << number(a - pad) << ", graph 0 to " << number(b + pad)
          << ", graph 1 fc rgb '#f6c4bd' fs solid 0.55 noborder behind\n";
    }
    for (const EventData& e : run.events) {
        const bool bad =
            e.kind == "crashed" || e.kind == "tracking-lost" || e.kind == "timeout" || e.kind == "error";
        s << "set arrow from " << number(seconds(run, e.stamp_ns)) << ", graph 0 to "
          << number(seconds(run, e.stamp_ns)) << ", graph 1 nohead dt 2 lw 1.5 lc rgb '"
          << (bad ? "#c0392b" : "#2471a3") << "' front\n";
    }
    return s.str();
}

/// Columns of frames.dat: 1 time (s from the first frame), 2 frame, 3 ape, 4 rpe, 5 compute_ms, 6.. metrics,
/// then lost (1: no pose once the algorithm had started).
void write_frame_data(const std::string& path, const RunData& run, const std::vector<std::string>& metrics) {
    std::ofstream out(path);
    out << "# time frame ape rpe compute_ms";
    for (const auto& m : metrics)
        out << ' ' << m;
    out << " lost\n";
    const std::vector<double> lost = series(run, "lost");
    for (std::size_t i = 0; i < run.frames.size(); ++i) {
        const FrameData& f = run.frames[i];
        out << number(seconds(run, f.stamp_ns)) << ' ' << f.frame << ' ' << number(f.ape) << ' '
            << number(f.rpe) << ' ' << number(f.compute_ms);
        for (const auto& m : metrics) {
            const auto it = f.inputs.find(m);
            out << ' ' << (it == f.inputs.end() ? "NaN" : number(it->second));
        }
        out << ' ' << number(lost[i]) << '\n';
    }
}

bool has(const RunData& run, double FrameData::*field) {
    return std::any_of(run.frames.begin(), run.frames.end(),
                       [&](const FrameData& f) { return std::isfinite(f.*field); });
}

std::string timeline_body(const RunData& run, const Diagnosis& d, const std::string& data,
                          const std::vector<std::string>& metrics, int panels) {
    std::ostringstream s;
    const double t1 = run.frames.empty() ? 1.0 : std::max(seconds(run, run.frames.back().stamp_ns), 1e-3);
    s << "set multiplot layout " << panels
      << ",1 title 'Error and input metrics over time (shaded: windows of "
      << "interest; dashed: events)'\n";
    s << "set lmargin 12\nset rmargin 4\nset tmargin 1\nset bmargin 1\nset grid\nset key top left opaque\n";
    s << "set xrange [0:" << number(t1) << "]\nset format x ''\n";
    s << window_shading(run, d);
    int panel = 0;
    const auto last_panel = [&]() {
        if (++panel == panels)
            s << "set format x '%g'\nset xlabel 'time since the first frame (s)'\nset bmargin 3\n";
    };
    const bool ape = has(run, &FrameData::ape), rpe = has(run, &FrameData::rpe);
    if (ape || rpe) {
        last_panel();
        s << "set ylabel 'error (m)'\nplot ";
        if (ape) s << quote(data) << " using 1:3 with lines lw 2 lc rgb '#c0392b' title 'APE'";
        if (ape && rpe) s << ", ";
        if (rpe) s << quote(data) << " using 1:4 with lines lw 1.5 lc rgb '#e67e22' title 'RPE'";
        s << "\n";
    }
    if (has(run, &FrameData::compute_ms)) {
        last_panel();
        s << "set ylabel 'compute (ms)'\nplot " << quote(data)
          << " using 1:5 with lines lw 1.5 lc rgb '#7d3c98' notitle\n";
    }
    for (std::size_t i = 0; i < metrics.size(); ++i) {
        if (metrics[i].rfind("perturbed_", 0) == 0) continue;
        last_panel();
        s << "set ylabel " << quote(metrics[i]) << "\nplot " << quote(data) << " using 1:" << 6 + i
          << " with lines lw 1.5 lc rgb '#1f618d' notitle\n";
    }
    std::vector<std::size_t> perturbed;
    for (std::size_t i = 0; i < metrics.size(); ++i)
        if (metrics[i].rfind("perturbed_", 0) == 0) perturbed.push_back(i);
    if (!perturbed.empty()) {
        last_panel();
        s << "set ylabel 'perturbed'\nset yrange [-0.1:1.1]\nset ytics ('no' 0, 'yes' 1)\nplot ";
        for (std::size_t k = 0; k < perturbed.size(); ++k)
            s << (k ? ", " : "") << quote(data) << " using 1:" << 6 + perturbed[k]
              << " with steps lw 2 title " << quote(metrics[perturbed[k]].substr(10));
        s << "\n";
    }
    s << "unset multiplot\n";
    return s.str();
}

struct TopView {
    int a = 0, b = 1; // the two axes of largest extent
    std::vector<std::array<double, 2>> gt;
    std::vector<std::array<double, 3>> est; // a, b, ape
    std::string note;
};

TopView top_view(const RunData& run, const OutputConfig& o) {
    TopView v;
    std::vector<geometry::Pose3> gt, est;
    for (const FrameData& f : run.frames)
        if (f.gt && f.est && f.gt_q && f.est_q) {
            gt.push_back(geometry::make_pose(
                {(*f.gt)[0], (*f.gt)[1], (*f.gt)[2]},
                Eigen::Quaterniond((*f.gt_q)[3], (*f.gt_q)[0], (*f.gt_q)[1], (*f.gt_q)[2])));
            est.push_back(geometry::make_pose(
                {(*f.est)[0], (*f.est)[1], (*f.est)[2]},
                Eigen::Quaterniond((*f.est_q)[3], (*f.est_q)[0], (*f.est_q)[1], (*f.est_q)[2])));
        }
    geometry::Sim3 S;
    v.note = "as estimated";
    if (o.align != "none" && gt.size() >= 3) {
        try {
            S = eval::alignment(gt, est, {eval::alignment_from_string(o.align), -1});
            v.note = "aligned (" + o.align + ")";
        } catch (const std::exception& e) {
            v.note = std::string("not aligned: ") + e.what();
        }
    }
    std::vector<std::array<double, 3>> gt_pts, est_pts;
    std::vector<double> ape;
    for (const FrameData& f : run.frames) {
        if (f.gt) gt_pts.push_back(*f.gt);
        if (f.est) {
            Eigen::Vector3d p((*f.est)[0], (*f.est)[1], (*f.est)[2]);
            p = S.scale * (S.rotation * p) + S.translation;
            est_pts.push_back({p.x(), p.y(), p.z()});
            ape.push_back(f.ape);
        }
    }
    const std::array<int, 3> order = plot::axes_by_extent(gt_pts.size() >= 2 ? gt_pts : est_pts);
    v.a = std::min(order[0], order[1]);
    v.b = std::max(order[0], order[1]);
    for (const auto& p : gt_pts)
        v.gt.push_back({p[v.a], p[v.b]});
    for (std::size_t i = 0; i < est_pts.size(); ++i)
        v.est.push_back({est_pts[i][v.a], est_pts[i][v.b], ape[i]});
    return v;
}

std::string trajectory_body(const TopView& v, const std::string& data_gt, const std::string& data_est,
                            bool coloured) {
    const char* axis[] = {"x", "y", "z"};
    std::ostringstream s;
    s << "set title "
      << quote(std::string("Trajectory top view: estimate ") + v.note + " against ground truth") << "\n";
    s << "set size ratio -1\nset grid\nset key top left opaque\n";
    s << "set xlabel '" << axis[v.a] << " (m)'\nset ylabel '" << axis[v.b] << " (m)'\n";
    if (coloured)
        s << "set palette defined (0 '#1a9850', 0.5 '#fee08b', 1 '#d73027')\nset cblabel 'APE (m)'\n";
    s << "plot ";
    bool first = true;
    if (!v.gt.empty()) {
        s << quote(data_gt) << " using 1:2 with lines lw 3 lc rgb '#555555' title 'ground truth'";
        first = false;
    }
    if (!v.est.empty()) {
        s << (first ? "" : ", ") << quote(data_est);
        if (coloured)
            s << " using 1:2:3 with linespoints lw 1.5 pt 7 ps 0.6 lc palette title 'estimate (colour: APE)'";
        else
            s << " using 1:2 with linespoints lw 1.5 pt 7 ps 0.6 lc rgb '#1f618d' title 'estimate'";
    }
    s << "\n";
    return s.str();
}

std::string scatter_body(const Diagnosis& d, const std::string& data, const std::vector<std::string>& metrics,
                         const std::vector<std::size_t>& chosen) {
    const int column = d.primary_error == "ape"   ? 3
                       : d.primary_error == "rpe" ? 4
                                                  : 6 + static_cast<int>(metrics.size());
    const int cols = chosen.size() <= 2 ? static_cast<int>(chosen.size()) : 3;
    const int rows = static_cast<int>((chosen.size() + static_cast<std::size_t>(cols) - 1) /
                                      static_cast<std::size_t>(cols));
    std::ostringstream s;
    s << "set multiplot layout " << rows << "," << cols << " title "
      << quote(d.primary_error + " against each input metric (rho: Spearman at lag 0)") << "\n";
    s << "set grid\nset offsets graph 0.04, graph 0.04, graph 0.04, graph 0.02\nset ylabel "
      << quote(d.primary_error == "lost" ? "lost (1: no pose)" : d.primary_error + " (m)") << "\n";
    for (std::size_t i : chosen) {
        double rho = kNaN;
        for (const MetricCorrelation& c : d.correlations)
            if (c.error == d.primary_error && c.metric == metrics[i])
                for (const LaggedCorrelation& l : c.lags)
                    if (l.lag == 0) rho = l.spearman;
        char title[160];
        std::snprintf(title, sizeof title, "%s (rho %s)", metrics[i].c_str(),
                      std::isfinite(rho) ? std::to_string(rho).substr(0, 5).c_str() : "n/a");
        s << "set title " << quote(title) << "\nset xlabel " << quote(metrics[i]) << "\nplot " << quote(data)
          << " using " << 6 + i << ":" << column << " with points pt 7 ps 0.7 lc rgb '#1f618d' notitle\n";
    }
    s << "unset multiplot\n";
    return s.str();
}

} // namespace

std::vector<Plot> write_plots(const std::string& dir, const RunData& run, const Diagnosis& d, const Config&,
                              const OutputConfig& o) {
    const std::string plots = dir + "/plots", data_dir = plots + "/data";
    fs::create_directories(data_dir);
    const std::vector<std::string> metrics = metric_names(run);
    const std::string data = data_dir + "/frames.dat";
    write_frame_data(data, run, metrics);
    std::vector<Plot> out;
    if (run.frames.empty()) return out;

    int panels = 0;
    panels += has(run, &FrameData::ape) || has(run, &FrameData::rpe);
    panels += has(run, &FrameData::compute_ms);
    bool perturbed = false;
    for (const auto& m : metrics) {
        if (m.rfind("perturbed_", 0) == 0)
            perturbed = true;
        else
            ++panels;
    }
    panels += perturbed;
    if (panels > 0) {
        run_gnuplot(o.gnuplot, data_dir + "/timeline.gp",
                    both_terminals(plots, "timeline", 1200, 110 + 150 * panels,
                                   timeline_body(run, d, data, metrics, panels)));
        out.push_back({"timeline", "Error and input metrics over time"});
    }

    const TopView v = top_view(run, o);
    if (!v.est.empty() || !v.gt.empty()) {
        std::ofstream g(data_dir + "/trajectory_gt.dat"), e(data_dir + "/trajectory_est.dat");
        for (const auto& p : v.gt)
            g << number(p[0]) << ' ' << number(p[1]) << '\n';
        bool coloured = false;
        for (const auto& p : v.est) {
            e << number(p[0]) << ' ' << number(p[1]) << ' ' << number(p[2]) << '\n';
            coloured = coloured || std::isfinite(p[2]);
        }
        g.close();
        e.close();
        run_gnuplot(o.gnuplot, data_dir + "/trajectory.gp",
                    both_terminals(plots, "trajectory", 900, 800,
                                   trajectory_body(v, data_dir + "/trajectory_gt.dat",
                                                   data_dir + "/trajectory_est.dat", coloured)));
        out.push_back({"trajectory", "Trajectory top view"});
    }

    std::vector<std::size_t> chosen;
    for (std::size_t i = 0; i < metrics.size(); ++i)
        if (metrics[i].rfind("perturbed_", 0) != 0) chosen.push_back(i);
    if (!d.primary_error.empty() && !chosen.empty()) {
        const int rows = static_cast<int>((chosen.size() + 2) / 3);
        run_gnuplot(o.gnuplot, data_dir + "/error_vs_metrics.gp",
                    both_terminals(plots, "error_vs_metrics", 1200, 60 + 340 * rows,
                                   scatter_body(d, data, metrics, chosen)));
        out.push_back({"error_vs_metrics", "Error against each input metric"});
    }
    return out;
}

std::string scan_plot_script(const std::string& png, const std::string& data, const std::string& title) {
    std::ostringstream s;
    s << "set terminal pngcairo noenhanced size 360,360 font 'DejaVu Sans,8'\nset output " << quote(png)
      << "\n";
    s << "set termoption noenhanced\nset title " << quote(title) << "\nset size ratio -1\nset grid\n"
      << "set xlabel 'x (m)'\nset ylabel 'y (m)'\n";
    s << "plot " << quote(data)
      << " using 1:2 with dots lc rgb '#1f618d' notitle, '-' using 1:2 with points pt 9 ps 1.5 "
      << "lc rgb '#c0392b' notitle\n0 0\ne\nunset output\n";
    return s.str();
}

} // namespace slamfuse::diagnose
