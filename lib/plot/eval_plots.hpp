#pragma once
// slam-eval --plot DIR: the figures evo users look at, from one trajectory evaluation.
#include "eval/trajectory_eval.hpp"

#include <string>
#include <vector>

namespace slamfuse::plot {

struct EvalPlotConfig {
    std::string gnuplot = "gnuplot"; // the plotting program (Debian gnuplot-nox)
    std::string title;               // above every figure, e.g. "est.txt against gt.txt"
};

struct EvalPlot {
    std::string name, title; // DIR/NAME.png and DIR/NAME.svg
};

/// Writes into DIR (created; data files and gnuplot scripts in DIR/data):
///   trajectory_top   the two axes of largest ground-truth extent: ground truth and aligned estimate
///   trajectory_side  the largest against the smallest extent (height for a ground vehicle)
///   ape_on_path      the top view with the aligned estimate coloured by its APE (m)
///   errors_over_time APE and RPE translation (m) against time (s from the first pair; pose index when
///                    there are no stamps)
///   rpe_by_length    box plots of the relative translation error (m) by sub-trajectory length, as
///                    rpg_trajectory_evaluation (the run's --subtraj lengths, else 10..50 % of the path)
/// Throws std::runtime_error when DIR cannot be written or gnuplot fails.
std::vector<EvalPlot> write_eval_plots(const std::string& dir, const eval::TrajectoryResult& result,
                                       const EvalPlotConfig& config = {});

} // namespace slamfuse::plot
