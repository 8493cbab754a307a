#pragma once
// What slam-diagnose writes in its output folder: diagnosis.json, plots (gnuplot), thumbnails, report.html.
#include "diagnose/diagnose.hpp"

#include <string>

namespace slamfuse::diagnose {

struct OutputConfig {
    std::string gnuplot = "gnuplot"; // the plotting program (Debian gnuplot-nox)
    std::size_t thumbs_around = 2;   // frames either side of each window's top frame of interest
    std::size_t thumb_windows = 12;  // windows (by rank) that get thumbnails
    std::string align = "se3";       // trajectory plot: se3, sim3 or none (the estimate onto ground truth)
};

/// A plot written as DIR/plots/NAME.png and NAME.svg.
struct Plot {
    std::string name, title;
};

/// One picture of a window: an image thumbnail (thumbs/frame_N.jpg) or a LiDAR top view (thumbs/scan_N.png).
struct ThumbFile {
    std::size_t window = 0; // index in Diagnosis::windows
    std::uint64_t frame = 0;
    std::string path; // relative to DIR
    std::string caption;
    bool failure_point = false;
};

struct Written {
    std::vector<Plot> plots;
    std::vector<ThumbFile> thumbs;
    std::vector<std::string> warnings; // plots that could not be made
};

/// The plots of a run into DIR/plots (data files in DIR/plots/data).
std::vector<Plot> write_plots(const std::string& dir, const RunData& run, const Diagnosis& d, const Config& c,
                              const OutputConfig& o);
/// A gnuplot script drawing one LiDAR scan's x, y points (`data`) from above, the sensor marked, as PNG.
std::string scan_plot_script(const std::string& png, const std::string& data, const std::string& title);
/// Thumbnails (and LiDAR top views, drawn by gnuplot) of the frames at and around each failure point.
std::vector<ThumbFile> write_thumbnails(const std::string& dir, const RunData& run, const Diagnosis& d,
                                        const OutputConfig& o);

/// diagnosis.json (schema slamfuse.diagnose/1, docs/diagnose.md).
std::string diagnosis_json(const RunData& run, const Diagnosis& d, const Config& c, const Written& w);
/// report.html: one page, every image embedded as a data: URI, no script or style from elsewhere.
std::string report_html(const std::string& dir, const RunData& run, const Diagnosis& d, const Written& w);

/// Creates DIR and writes everything; returns what was written.
Written write_outputs(const std::string& dir, const RunData& run, const Diagnosis& d, const Config& c,
                      const OutputConfig& o);

} // namespace slamfuse::diagnose
