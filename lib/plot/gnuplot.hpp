#pragma once
// Plots drawn by gnuplot (Debian gnuplot-nox): every figure twice, as PNG (pngcairo) and as SVG.
#include <string>

namespace slamfuse::plot {

/// Writes `script` to `path` and runs `gnuplot path` (stdout and stderr to path.log, removed on success);
/// throws std::runtime_error with gnuplot's message, or naming the package when it cannot be run.
void run_gnuplot(const std::string& gnuplot, const std::string& path, const std::string& script);

/// A gnuplot single-quoted string ('' stands for ').
std::string quote(const std::string& s);
/// A number as gnuplot reads it; NaN for what is not finite (scripts set `datafile missing 'NaN'`).
std::string number(double v);
/// `body` once for DIR/NAME.png and once for DIR/NAME.svg, W x H pixels, DejaVu Sans 10.
std::string both_terminals(const std::string& dir, const std::string& name, int width, int height,
                           const std::string& body);

} // namespace slamfuse::plot
