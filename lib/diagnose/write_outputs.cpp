#include "diagnose/report.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace slamfuse::diagnose {

namespace {

void write_text(const std::string& path, const std::string& text) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error(path + ": cannot write");
}

} // namespace

Written write_outputs(const std::string& dir, const RunData& run, const Diagnosis& d, const Config& c,
                      const OutputConfig& o) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw std::runtime_error(dir + ": cannot create the output folder");
    Written w;
    // Plots and LiDAR top views need gnuplot; without it the rest is still written.
    try {
        w.plots = write_plots(dir, run, d, c, o);
    } catch (const std::runtime_error& e) {
        w.warnings.push_back(std::string("no plots: ") + e.what());
    }
    try {
        w.thumbs = write_thumbnails(dir, run, d, o);
    } catch (const std::runtime_error& e) {
        w.warnings.push_back(std::string("no thumbnails: ") + e.what());
    }
    write_text(dir + "/diagnosis.json", diagnosis_json(run, d, c, w));
    write_text(dir + "/report.html", report_html(dir, run, d, w));
    return w;
}

} // namespace slamfuse::diagnose
