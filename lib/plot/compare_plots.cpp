#include "plot/compare_plots.hpp"

#include "plot/gnuplot.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace slamfuse::plot {

namespace {

const char* const kColours[] = {"#1f618d", "#c0392b", "#27ae60", "#8e44ad", "#e67e22", "#16a085", "#7f8c8d"};

void write_series(const std::string& path, const std::vector<double>& t, const std::vector<double>& v) {
    std::ofstream out(path);
    for (std::size_t i = 0; i < v.size(); ++i)
        out << number(i < t.size() ? t[i] : static_cast<double>(i)) << ' ' << number(v[i]) << '\n';
    if (!out) throw std::runtime_error(path + ": cannot write");
}

std::string box_body(const std::string& title, const std::string& ylabel,
                     const std::vector<std::pair<std::string, std::string>>& runs) {
    std::ostringstream s;
    s << "set title " << quote(title) << "\nset grid ytics\nset ylabel " << quote(ylabel) << "\n";
    s << "set style fill solid 0.35 border -1\nset style boxplot outliers pointtype 7\nset style data "
         "boxplot\n";
    s << "set boxwidth 0.5\nset pointsize 0.4\nunset key\nset xrange [0.3:" << runs.size() + 0.7
      << "]\nset xtics (";
    for (std::size_t k = 0; k < runs.size(); ++k)
        s << (k ? ", " : "") << quote(runs[k].first) << " " << k + 1;
    s << ")\nplot ";
    for (std::size_t k = 0; k < runs.size(); ++k)
        s << (k ? ", " : "") << quote(runs[k].second) << " using (" << k + 1 << "):2 lc rgb '"
          << kColours[k % std::size(kColours)] << "'";
    s << "\n";
    return s.str();
}

} // namespace

std::vector<std::string> write_compare_plots(const std::string& dir, const eval::Comparison& c,
                                             const std::string& gnuplot) {
    const std::string data = dir + "/data";
    std::error_code ec;
    std::filesystem::create_directories(data, ec);
    if (ec) throw std::runtime_error(data + ": " + ec.message());
    std::vector<std::pair<std::string, std::string>> ape, rpe; // label, data file
    for (std::size_t k = 0; k < c.runs.size(); ++k) {
        const eval::ComparedRun& r = c.runs[k];
        if (!r.ape_trans_m.empty()) {
            ape.emplace_back(r.label, data + "/ape_" + std::to_string(k + 1) + ".dat");
            write_series(ape.back().second, r.time_s, r.ape_trans_m);
        }
        if (!r.rpe_trans_m.empty()) {
            rpe.emplace_back(r.label, data + "/rpe_" + std::to_string(k + 1) + ".dat");
            write_series(rpe.back().second, r.rpe_time_s, r.rpe_trans_m);
        }
    }
    std::vector<std::string> written;
    const auto draw = [&](const std::string& name, int w, int h, const std::string& body) {
        run_gnuplot(gnuplot, data + "/" + name + ".gp", both_terminals(dir, name, w, h, body));
        written.push_back(name);
    };
    const int width = 300 + 140 * static_cast<int>(std::max(ape.size(), rpe.size()));
    if (!ape.empty()) draw("ape_box", width, 600, box_body("APE translation by run", "APE (m)", ape));
    if (!rpe.empty()) draw("rpe_box", width, 600, box_body("RPE translation by run", "RPE (m)", rpe));
    if (!ape.empty()) {
        std::ostringstream s;
        s << "set title 'APE translation over time'\nset grid\nset key top left opaque\n";
        s << "set xlabel 'time since the first pair (s)'\nset ylabel 'APE (m)'\nplot ";
        for (std::size_t k = 0; k < ape.size(); ++k)
            s << (k ? ", " : "") << quote(ape[k].second) << " using 1:2 with lines lw 1.5 lc rgb '"
              << kColours[k % std::size(kColours)] << "' title " << quote(ape[k].first);
        s << "\n";
        draw("ape_over_time", 1100, 550, s.str());
    }
    return written;
}

} // namespace slamfuse::plot
