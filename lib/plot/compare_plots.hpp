#pragma once
// slam-compare --plot DIR: several runs' errors side by side, as evo_res plots them.
#include "eval/compare.hpp"

#include <string>
#include <vector>

namespace slamfuse::plot {

/// Into DIR (data and scripts in DIR/data), for the runs whose results kept their errors
/// (slam-eval --json --json-errors):
///   ape_box, rpe_box   APE and RPE translation (m) of each run as box plots (median, quartiles, whiskers
///                      at 1.5 IQR, outliers as points: gnuplot's boxplot)
///   ape_over_time      every run's APE (m) against time, overlaid
/// Returns the names written (none when no run kept its errors). Throws std::runtime_error on failure.
std::vector<std::string> write_compare_plots(const std::string& dir, const eval::Comparison& c,
                                             const std::string& gnuplot = "gnuplot");

} // namespace slamfuse::plot
