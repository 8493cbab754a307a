#pragma once
// Several results of slam-eval --json side by side, as evo_res compares evo's result files.
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::eval {

/// One column of the comparison: its name, unit and where it is in the result JSON.
struct CompareColumn {
    std::string name, unit, json_pointer; // e.g. "ape_rmse", "m", "/ape/trans/rmse"
};
/// The columns, in table order: pairs, APE and RPE translation statistics, KITTI, timing, memory, failure.
const std::vector<CompareColumn>& compare_columns();

struct ComparedRun {
    std::string label, path;
    std::vector<std::optional<double>> values; // one per compare_columns(); empty: not in the result
    std::vector<double> time_s, ape_trans_m;   // --json-errors series (empty when not kept)
    std::vector<double> rpe_time_s, rpe_trans_m;
    std::string settings;                         // the result's `settings` as compact JSON ("" when absent)
    std::string algorithm, dataset, perturbation; // stream mode: what the stream said ("" when absent)
};

struct Comparison {
    std::vector<ComparedRun> runs;
    std::vector<std::string> warnings; // results computed with different settings, missing series
};

/// Reads each "PATH" or "LABEL=PATH" (label: the file's stem; the parent folder's name when stems repeat,
/// as every sweep cell's eval.json). Throws std::runtime_error naming the file for unreadable or non-
/// slamfuse.eval JSON.
Comparison read_results(const std::vector<std::string>& arguments);

enum class TableFormat { Text, Csv, Markdown, Latex };
TableFormat table_format_from_string(const std::string& name); // throws std::invalid_argument
/// One row per run: its label, then `algorithm`, `dataset` (DATASET/SEQUENCE) and `perturbation` when any
/// run has them (stream-mode results), then one column per compare_columns() entry (values that are absent:
/// empty in CSV, a dash elsewhere); numbers with 6 significant digits (CSV: 17).
std::string comparison_table(const Comparison& c, TableFormat format);

} // namespace slamfuse::eval
