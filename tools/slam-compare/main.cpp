// slam-compare: several slam-eval results side by side (a table; box plots and overlays with --plot), as
// evo_res does for evo's results. A tool of its own: its input is result files, not trajectories.
#include "cli/options.hpp"
#include "eval/compare.hpp"
#include "plot/compare_plots.hpp"

#include <cstdio>

using namespace slamfuse;

int main(int argc, char** argv) {
    return cli::run("slam-compare", [&]() -> int {
        auto app_ptr = cli::make_app("Compare slam-eval results (slam-eval --json; --json-errors keeps the "
                                     "series for --plot): one row a run.\nEach RESULT is FILE.json or "
                                     "LABEL=FILE.json (label: the file's stem, or its folder's name when "
                                     "stems repeat).");
        CLI::App& app = *app_ptr;
        std::vector<std::string> results;
        std::string format = "text", plot_dir, gnuplot = "gnuplot";
        app.add_option("results", results, "slam-eval --json results")->required();
        app.add_option("--format", format, "text, csv, markdown, latex")->capture_default_str();
        app.add_option("--plot", plot_dir, "write box plots of APE and RPE and APE over time into DIR");
        app.add_option("--gnuplot", gnuplot, "the plotting program for --plot")->capture_default_str();
        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        eval::TableFormat table;
        try {
            table = eval::table_format_from_string(format);
        } catch (const std::invalid_argument& e) {
            throw UsageError(e.what());
        }
        eval::Comparison c;
        try {
            c = eval::read_results(results);
        } catch (const std::runtime_error& e) {
            throw Failure(e.what());
        }
        for (const auto& w : c.warnings)
            cli::warn(w);
        std::fputs(eval::comparison_table(c, table).c_str(), stdout);
        std::fflush(stdout);
        if (!plot_dir.empty()) {
            std::vector<std::string> written;
            try {
                written = plot::write_compare_plots(plot_dir, c, gnuplot);
            } catch (const std::runtime_error& e) {
                throw Failure(std::string("--plot: ") + e.what());
            }
            if (written.empty())
                throw Failure(
                    "--plot: no result kept its errors: make them with slam-eval --json --json-errors");
        }
        return kOk;
    });
}
