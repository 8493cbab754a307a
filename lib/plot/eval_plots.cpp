#include "plot/eval_plots.hpp"

#include "eval/subtrajectory.hpp"

#include "plot/gnuplot.hpp"
#include "plot/views.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace slamfuse::plot {

namespace {

const char* const kAxis[] = {"x", "y", "z"};

std::vector<std::array<double, 3>> positions(const std::vector<geometry::Pose3>& poses) {
    std::vector<std::array<double, 3>> out;
    out.reserve(poses.size());
    for (const auto& p : poses)
        out.push_back({p.translation().x(), p.translation().y(), p.translation().z()});
    return out;
}

void write_file(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error(path + ": cannot write");
}

std::string path_view_body(const std::string& title, int a, int b, const std::string& data, bool coloured) {
    std::ostringstream s;
    s << "set title " << quote(title) << "\nset size ratio -1\nset grid\nset key top left opaque\n";
    s << "set xlabel '" << kAxis[a] << " (m)'\nset ylabel '" << kAxis[b] << " (m)'\n";
    const std::string ga = std::to_string(a + 1), gb = std::to_string(b + 1);
    const std::string ea = std::to_string(a + 4), eb = std::to_string(b + 4);
    s << "plot " << quote(data) << " using " << ga << ":" << gb
      << " with lines lw 3 lc rgb '#555555' title 'ground truth', " << quote(data) << " using " << ea << ":"
      << eb;
    if (coloured)
        s << ":7 with linespoints lw 1.5 pt 7 ps 0.5 lc palette title 'estimate (aligned; colour: APE)'\n";
    else
        s << " with lines lw 2 lc rgb '#1f618d' title 'estimate (aligned)'\n";
    return s.str();
}

} // namespace

std::vector<EvalPlot> write_eval_plots(const std::string& dir, const eval::TrajectoryResult& r,
                                       const EvalPlotConfig& config) {
    namespace fs = std::filesystem;
    const std::string data_dir = dir + "/data";
    std::error_code ec;
    fs::create_directories(data_dir, ec);
    if (ec) throw std::runtime_error(data_dir + ": " + ec.message());
    const eval::Matched& m = r.matched;
    const auto gt = positions(m.gt), est = positions(m.est);
    const std::vector<double> t = eval::pair_times(m);
    const bool stamped = m.stamp_ns.size() == m.size();
    const std::string head = config.title.empty() ? "" : config.title + ": ";

    // pairs.dat: gt x y z, aligned est x y z, APE (m), time; rpe.dat: time of the pair's end, RPE (m).
    // A blank line (gnuplot: the line breaks) where no pair comes for more than 10 median steps.
    std::vector<double> steps;
    for (std::size_t i = 1; i < t.size(); ++i)
        steps.push_back(t[i] - t[i - 1]);
    std::nth_element(steps.begin(), steps.begin() + static_cast<std::ptrdiff_t>(steps.size() / 2),
                     steps.end());
    const double gap = steps.empty() ? std::numeric_limits<double>::infinity() : 10 * steps[steps.size() / 2];
    std::ostringstream pairs, rpe;
    for (std::size_t i = 0; i < m.size(); ++i) {
        if (i > 0 && t[i] - t[i - 1] > gap) pairs << '\n';
        pairs << number(gt[i][0]) << ' ' << number(gt[i][1]) << ' ' << number(gt[i][2]) << ' '
              << number(est[i][0]) << ' ' << number(est[i][1]) << ' ' << number(est[i][2]) << ' '
              << number(i < r.ape.trans.size() ? r.ape.trans[i] : std::numeric_limits<double>::quiet_NaN())
              << ' ' << number(t[i]) << '\n';
    }
    for (std::size_t k = 0; k < r.rpe_pairs.size() && k < r.rpe.trans.size(); ++k) {
        if (k > 0 && t[r.rpe_pairs[k].second] - t[r.rpe_pairs[k - 1].second] > gap) rpe << '\n';
        rpe << number(t[r.rpe_pairs[k].second]) << ' ' << number(r.rpe.trans[k]) << '\n';
    }
    const std::string pairs_dat = data_dir + "/pairs.dat", rpe_dat = data_dir + "/rpe.dat";
    write_file(pairs_dat, pairs.str());
    write_file(rpe_dat, rpe.str());

    const std::array<int, 3> order = axes_by_extent(gt);
    const int top_a = std::min(order[0], order[1]), top_b = std::max(order[0], order[1]);
    std::vector<EvalPlot> out;
    const auto draw = [&](const std::string& name, const std::string& title, int w, int h,
                          const std::string& body) {
        run_gnuplot(config.gnuplot, data_dir + "/" + name + ".gp", both_terminals(dir, name, w, h, body));
        out.push_back({name, title});
    };
    draw("trajectory_top", "Top view", 900, 800,
         path_view_body(head + "top view (" + kAxis[top_a] + kAxis[top_b] + ")", top_a, top_b, pairs_dat,
                        false));
    draw("trajectory_side", "Side view", 900, 500,
         path_view_body(head + "side view (" + kAxis[order[0]] + kAxis[order[2]] + ")", order[0], order[2],
                        pairs_dat, false));
    draw("ape_on_path", "APE on the path", 900, 800,
         "set palette defined (0 '#1a9850', 0.5 '#fee08b', 1 '#d73027')\nset cblabel 'APE (m)'\n" +
             path_view_body(head + "APE (m) along the aligned estimate", top_a, top_b, pairs_dat, true));

    std::ostringstream s;
    s << "set multiplot layout 2,1 title " << quote(head + "error over time") << "\n";
    s << "set grid\nset key top left opaque\nset lmargin 12\nset ylabel 'APE (m)'\n";
    s << "set xlabel '" << (stamped ? "time since the first pair (s)" : "pose index") << "'\n";
    s << "plot " << quote(pairs_dat)
      << " using 8:7 with lines lw 1.5 lc rgb '#c0392b' title 'APE translation'\n";
    s << "set ylabel 'RPE (m)'\n";
    if (r.rpe_pairs.empty())
        s << "set label 1 'no RPE pairs' at graph 0.5, graph 0.5 center\nplot NaN notitle\n";
    else
        s << "plot " << quote(rpe_dat)
          << " using 1:2 with lines lw 1.5 lc rgb '#e67e22' title 'RPE translation (at the pair''s end)'\n";
    s << "unset multiplot\n";
    draw("errors_over_time", "APE and RPE over time", 1100, 700, s.str());

    // Relative translation error by sub-trajectory length (rpg): the run's own --subtraj result, else rpg's
    // default lengths (10..50 % of the path) on the aligned pairs (translation errors do not depend on a
    // rigid alignment; a sim3 one has scaled the estimate already).
    eval::SubtrajectoryResult sub;
    if (r.subtrajectory) {
        sub = *r.subtrajectory;
    } else if (m.size() >= 2) {
        double length = 0;
        for (std::size_t i = 1; i < m.size(); ++i)
            length += (m.gt[i].translation() - m.gt[i - 1].translation()).norm();
        sub = eval::subtrajectory_errors(m.gt, m.est, length, 1.0, {});
    }
    std::ostringstream lengths, ticks;
    int boxes = 0;
    for (const eval::SubtrajectoryLength& l : sub.lengths) {
        if (l.trans_values.empty()) continue;
        ++boxes;
        for (double v : l.trans_values)
            lengths << boxes << ' ' << number(v) << '\n';
        ticks << (boxes > 1 ? ", " : "") << quote(number(l.length) + " m") << ' ' << boxes;
    }
    if (boxes > 0) {
        const std::string lengths_dat = data_dir + "/rpe_by_length.dat";
        write_file(lengths_dat, lengths.str());
        std::ostringstream b;
        b << "set title " << quote(head + "relative translation error by sub-trajectory length (rpg)")
          << "\n";
        b << "set grid ytics\nset ylabel 'translation error (m)'\nset xlabel 'sub-trajectory length'\n";
        b << "set style fill solid 0.35 border -1\nset style boxplot outliers pointtype 7\nset style data "
             "boxplot\n";
        b << "set boxwidth 0.5\nset pointsize 0.4\nunset key\nset xrange [0.3:" << boxes + 0.7 << "]\n";
        b << "set xtics (" << ticks.str() << ")\n";
        b << "plot for [k=1:" << boxes << "] " << quote(lengths_dat)
          << " using (k):($1 == k ? $2 : NaN) lc rgb '#1f618d'\n";
        draw("rpe_by_length", "Relative error by sub-trajectory length", 900, 600, b.str());
    }
    return out;
}

} // namespace slamfuse::plot
