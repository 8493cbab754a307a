// slam-diagnose: frames of interest, windows around failures, correlation of the error with the input
// metrics, plots, thumbnails and a report, from an enriched stream (slam-eval --emit-stream) or a
// slam-eval per-frame CSV.
#include "cli/options.hpp"
#include "diagnose/load.hpp"
#include "diagnose/report.hpp"
#include "stream/reader.hpp"

#include <cstdio>

using namespace slamfuse;

namespace {

void print_summary(const diagnose::RunData& run, const diagnose::Diagnosis& d, const std::string& dir) {
    std::printf("%zu frames, %zu frames of interest, %zu window(s)\n", run.frames.size(), d.frames.size(),
                d.windows.size());
    for (std::size_t i = 0; i < d.windows.size(); ++i) {
        const auto& w = d.windows[i];
        std::printf("#%zu frames %llu-%llu score %.3g: %s\n   replay: %s\n", i + 1,
                    static_cast<unsigned long long>(w.first), static_cast<unsigned long long>(w.last),
                    w.score, w.frames.front().reasons.front().kind.c_str(), w.replay.c_str());
    }
    if (!d.headline.empty()) std::printf("%s\n", d.headline.c_str());
    if (!d.correlation_headline.empty()) std::printf("%s\n", d.correlation_headline.c_str());
    std::printf("report: %s/report.html\n", dir.c_str());
}

} // namespace

int main(int argc, char** argv) {
    return cli::run("slam-diagnose", [&]() -> int {
        auto app_ptr = cli::make_app(
            "Diagnose a SLAM run: frames of interest, failure windows, correlation of the error with input "
            "metrics,\nplots, thumbnails, restart commands and report.html in DIR. Reads an enriched stream "
            "(slam-eval --emit-stream)\nor slam-eval's per-frame CSV (--csv).");
        CLI::App& app = *app_ptr;
        cli::StreamOptions io;
        diagnose::Config c;
        diagnose::OutputConfig o;
        diagnose::LoadConfig load;
        std::string dir, csv;
        cli::add_input(app, io);
        app.add_option("-o,--output-dir", dir,
                       "folder to write diagnosis.json, plots/, thumbs/ and report.html")
            ->required();
        app.add_option("--csv", csv, "read slam-eval --per-frame CSV instead of a stream");
        app.add_option("--ape", c.ape, "frames whose APE exceeds M metres are of interest");
        app.add_option("--rpe", c.rpe, "frames whose RPE exceeds M metres are of interest");
        app.add_option("--time", c.time_s, "frames that take more than S seconds to compute are of interest");
        app.add_option("--jump", c.jump,
                       "frames whose estimate moved more than M metres since the last are of interest");
        app.add_option("--window", c.window, "frames either side of each frame of interest")
            ->capture_default_str();
        app.add_option("--spike-k", c.spike_k, "a rise above k spreads over the running median is a spike")
            ->capture_default_str();
        app.add_option("--spike-baseline", c.spike_baseline, "frames in the running baseline of a spike")
            ->capture_default_str();
        app.add_option("--max-lag", c.max_lag, "correlations at lags -N..N frames")->capture_default_str();
        app.add_option(
               "--error", c.error,
               "rank input metrics against lost (frames without a pose), rpe, ape, or auto (the first "
               "of these the run has)")
            ->check(CLI::IsMember({"auto", "lost", "rpe", "ape"}))
            ->capture_default_str();
        app.add_option("--align", o.align, "trajectory plot alignment: se3, sim3, none")
            ->capture_default_str();
        app.add_option("--thumb-width", load.thumbnail_width, "thumbnail width in pixels")
            ->capture_default_str();
        app.add_option("--gnuplot", o.gnuplot, "the gnuplot program")->capture_default_str();
        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        if (!csv.empty() && io.input != "-") throw UsageError("give either --csv or -i, not both");
        if (c.max_lag < 0) throw UsageError("--max-lag must be >= 0");
        if (load.thumbnail_width < 8) throw UsageError("--thumb-width must be at least 8");
        if (o.align != "se3" && o.align != "sim3" && o.align != "none")
            throw UsageError("--align must be se3, sim3 or none");
        for (const auto* t : {&c.ape, &c.rpe, &c.time_s, &c.jump})
            if (*t && !(**t >= 0)) throw UsageError("thresholds must be >= 0");

        diagnose::RunData run;
        if (!csv.empty()) {
            try {
                run = diagnose::load_csv(csv);
            } catch (const std::runtime_error& e) {
                throw Failure(e.what());
            }
        } else {
            stream::Reader reader(cli::open_input(io.input, io.force));
            run = diagnose::load_stream(reader, load);
        }
        diagnose::note_missing(run);
        for (const auto& w : run.warnings)
            cli::warn(w);
        const diagnose::Diagnosis d = diagnose::diagnose(run, c);
        diagnose::Written written;
        try {
            written = diagnose::write_outputs(dir, run, d, c, o);
        } catch (const std::runtime_error& e) {
            throw Failure(e.what());
        }
        for (const auto& w : written.warnings)
            cli::warn(w);
        print_summary(run, d, dir);
        if (!run.fault.empty())
            throw Failure("input stream: " + run.fault + " (the diagnosis covers the frames before it)",
                          kCorrupt);
        if (run.frames.empty())
            throw Failure("the input holds no frames to diagnose (the report says what is missing)");
        return kOk;
    });
}
