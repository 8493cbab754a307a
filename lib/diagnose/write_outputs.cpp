#include "diagnose/report.hpp"
#include "stream/output_file.hpp"

#include <filesystem>
#include <stdexcept>

namespace slamfuse::diagnose {

Written write_outputs(const std::string& dir, const RunData& run, const Diagnosis& d, const Config& c,
                      const OutputConfig& o) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw std::runtime_error(dir + ": cannot create the output folder");
    // report.html, written last, marks a finished folder: an earlier run's goes first.
    std::filesystem::remove(dir + "/report.html", ec);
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
    stream::write_file(dir + "/diagnosis.json", diagnosis_json(run, d, c, w));
    stream::write_file(dir + "/report.html", report_html(dir, run, d, w));
    return w;
}

} // namespace slamfuse::diagnose
