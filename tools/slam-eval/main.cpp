// slam-eval: trajectory metrics (APE, RPE, KITTI), input and run metrics, failure detection.
#include "bag/bag.hpp"
#include "bag/trajectory.hpp"
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "eval/stream_eval.hpp"
#include "geometry/trajectory_io.hpp"
#include "plot/eval_plots.hpp"
#include "slamfuse/version.hpp"
#include "stream/error.hpp"
#include "stream/reader.hpp"
#include "stream/sha256.hpp"
#include "stream/stage.hpp"

#include <cstdio>
#include <filesystem>
#include <memory>

using namespace slamfuse;

namespace {

struct Options {
    std::vector<std::string> gt, est, gt_times, est_times; // one pair per sequence
    std::string gt_format = "auto", est_format = "auto";
    std::string associate = "auto", align = "se3", rpe_unit = "f", poses = "auto";
    std::string t_offset, t_start, t_end, plane, subtraj_lengths;
    bool subtraj = false;
    double max_dt = 0.01, rpe_delta = 1;
    long align_first = -1;
    bool all_pairs = false, kitti = false, json = false, json_errors = false, check = false,
         no_inputs = false, no_fail_events = false;
    std::string per_frame, emit, plot_dir, gnuplot = "gnuplot";
    std::optional<double> fail_ape, fail_rpe, fail_time;
    std::optional<std::size_t> fail_stuck;
    int orb_features = 1000;
};

geometry::Trajectory read(const std::string& path, const std::string& format, const std::string& times,
                          std::vector<std::string>& warnings) {
    try {
        bag::BagSpec spec;
        if (bag::parse_bag_spec(path, spec)) return bag::read_bag_trajectory(spec);
    } catch (const bag::BagError& e) {
        throw Failure(e.what());
    }
    geometry::ReadOptions o;
    o.format = geometry::trajectory_format_from_string(format);
    o.times_path = times;
    o.warnings = &warnings;
    try {
        return geometry::read_trajectory(path, o);
    } catch (const geometry::TrajectoryError& e) {
        throw Failure(e.what());
    }
}

/// Seconds as exact decimal text ("1311868164.363181", "-0.25") in nanoseconds.
std::int64_t seconds_option(const std::string& name, const std::string& text) {
    try {
        return geometry::parse_scaled_1e9(text);
    } catch (const std::invalid_argument&) {
        throw UsageError(name + " '" + text + "' is not a number of seconds");
    }
}

eval::StreamEvalConfig config_of(const Options& o) {
    eval::StreamEvalConfig c;
    try {
        // auto: by frame id in stream mode (what the converter grouped), nearest stamp (evo) in file mode.
        const bool file = !o.gt.empty() || !o.est.empty();
        const std::string method = o.associate != "auto" ? o.associate : file ? "nearest" : "frame";
        if (file && method == "frame")
            throw UsageError("--associate frame needs stream mode (no --gt/--est)");
        c.trajectory.associate = {eval::association_from_string(method), o.max_dt};
        c.trajectory.align = {eval::alignment_from_string(o.align), o.align_first};
        if (o.poses != "auto" && file) throw UsageError("--poses needs stream mode (no --gt/--est)");
        if (o.poses == "online")
            c.poses = eval::PoseChoice::Online;
        else if (o.poses == "final")
            c.poses = eval::PoseChoice::Final;
        else if (o.poses != "auto")
            throw UsageError("--poses '" + o.poses + "': expected auto, online or final");
        c.trajectory.rpe.delta = o.rpe_delta;
        c.trajectory.rpe.unit = eval::delta_unit_from_string(o.rpe_unit);
        if (!o.plane.empty()) c.trajectory.plane = eval::plane_from_string(o.plane);
        if (o.subtraj || !o.subtraj_lengths.empty())
            c.trajectory.subtrajectory = o.subtraj_lengths.empty()
                                             ? eval::SubtrajectoryOptions{}
                                             : eval::parse_subtrajectory_lengths(o.subtraj_lengths);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    if (!o.t_offset.empty()) {
        c.trajectory.t_offset_ns = seconds_option("--t-offset", o.t_offset);
        if (c.trajectory.associate.method == eval::Association::Frame ||
            c.trajectory.associate.method == eval::Association::Index)
            throw UsageError(
                "--t-offset needs association by time (--associate nearest, greedy or interpolate)");
    }
    if (!o.t_start.empty()) c.trajectory.window.start_ns = seconds_option("--t-start", o.t_start);
    if (!o.t_end.empty()) c.trajectory.window.end_ns = seconds_option("--t-end", o.t_end);
    if (c.trajectory.window.start_ns && c.trajectory.window.end_ns &&
        *c.trajectory.window.start_ns > *c.trajectory.window.end_ns)
        throw UsageError("--t-start " + o.t_start + " is after --t-end " + o.t_end);
    if (!(o.max_dt >= 0)) throw UsageError("--max-dt must be >= 0");
    if (!(o.rpe_delta > 0)) throw UsageError("--rpe-delta must be > 0");
    if (o.align_first == 0 || o.align_first < -1) throw UsageError("--align-first must be >= 1");
    c.trajectory.rpe.all_pairs = o.all_pairs;
    c.trajectory.kitti = o.kitti;
    c.failure = {o.fail_ape, o.fail_rpe, o.fail_stuck, o.fail_time, !o.no_fail_events};
    c.input_metrics = !o.no_inputs;
    c.orb_features = o.orb_features;
    return c;
}

/// The i-th of a repeatable option given once per pair (or not at all).
std::string nth(const std::vector<std::string>& values, std::size_t i) {
    return values.empty() ? std::string() : values[i];
}

eval::TrajectoryResult evaluate(const geometry::Trajectory& gt, const geometry::Trajectory& est,
                                const eval::TrajectoryConfig& config) {
    try {
        return eval::evaluate_trajectory(gt, est, config);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    } catch (const std::runtime_error& e) {
        throw Failure(e.what());
    }
}

eval::Summary file_mode(const Options& o, const eval::StreamEvalConfig& c) {
    eval::Summary s;
    s.mode = "file";
    s.settings = c.trajectory;
    if (o.gt.size() == 1) {
        s.gt_source = o.gt[0];
        s.est_source = o.est[0];
        const geometry::Trajectory gt = read(o.gt[0], o.gt_format, nth(o.gt_times, 0), s.warnings);
        const geometry::Trajectory est = read(o.est[0], o.est_format, nth(o.est_times, 0), s.warnings);
        s.trajectory = evaluate(gt, est, c.trajectory);
        for (auto& w : s.trajectory->warnings)
            s.warnings.push_back(w);
        s.frames = eval::frame_rows(*s.trajectory, est);
        s.failure = eval::detect_failure(s.frames, est.poses, {}, c.failure);
        return s;
    }
    // Several sequences: each evaluated alone; KITTI over the segments of all of them, as the devkit.
    std::vector<eval::KittiSegment> all;
    for (std::size_t i = 0; i < o.gt.size(); ++i) {
        const geometry::Trajectory gt = read(o.gt[i], o.gt_format, nth(o.gt_times, i), s.warnings);
        const geometry::Trajectory est = read(o.est[i], o.est_format, nth(o.est_times, i), s.warnings);
        eval::SequenceSummary q{o.gt[i], o.est[i], evaluate(gt, est, c.trajectory)};
        for (auto& w : q.trajectory.warnings)
            s.warnings.push_back(o.est[i] + ": " + w);
        all.insert(all.end(), q.trajectory.kitti_segments.begin(), q.trajectory.kitti_segments.end());
        s.sequences.push_back(std::move(q));
    }
    if (c.trajectory.kitti) s.kitti_all = eval::kitti_summary(all);
    return s;
}

/// The files of file mode with their SHA-256 (of the bag file for bag:FILE:TOPIC), pair by pair.
std::vector<eval::InputFile> input_files(const Options& o) {
    std::vector<eval::InputFile> files;
    const std::pair<const char*, const std::vector<std::string>*> named[] = {
        {"gt", &o.gt}, {"est", &o.est}, {"gt_times", &o.gt_times}, {"est_times", &o.est_times}};
    for (std::size_t i = 0; i < o.gt.size(); ++i)
        for (const auto& [role, paths] : named) {
            if (i >= paths->size()) continue;
            const std::string& path = (*paths)[i];
            bag::BagSpec spec;
            const std::string file = bag::parse_bag_spec(path, spec) ? spec.file : path;
            eval::InputFile f{role, path, "", 0};
            try {
                f.sha256 = stream::sha256_file(file, &f.bytes);
            } catch (const std::runtime_error& e) {
                throw Failure(e.what());
            }
            files.push_back(f);
        }
    return files;
}

eval::Summary stream_mode(const Options& o, const eval::StreamEvalConfig& c, const cli::StreamOptions& io,
                          int argc, char** argv) {
    const int in = cli::open_input(io.input, io.force);
    cli::Progress progress = cli::stream_progress(in, io.quiet, o.emit == "-");
    eval::StreamEvalConfig config = c;
    config.on_record = [&progress](const stream::Record& r) { progress.record(r); };
    stream::Reader reader(in);
    std::optional<cli::Output> file;
    std::unique_ptr<stream::Writer> writer;
    std::unique_ptr<stream::StageOutput> output;
    if (!o.emit.empty()) {
        file.emplace(o.emit, io.force);
        writer = std::make_unique<stream::Writer>(file->fd(),
                                                  stream::WriterOptions{.compression = file->compression()});
        output = std::make_unique<stream::StageOutput>(*writer, cli::provenance(argc, argv));
    }
    try {
        eval::Summary summary = eval::evaluate_stream(reader, config, output.get());
        if (file) file->commit();
        progress.finish();
        return summary;
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    } catch (const stream::StreamError&) {
        throw;
    } catch (const std::runtime_error& e) {
        throw Failure(e.what());
    }
}

} // namespace

int main(int argc, char** argv) {
    return cli::run("slam-eval", [&]() -> int {
        auto app_ptr = cli::make_app("Evaluate SLAM estimates: APE, RPE and KITTI segment errors against "
                                     "ground truth, input and run metrics,\n"
                                     "failure detection. File mode: --gt FILE --est FILE (tum, kitti, "
                                     "euroc, bag:FILE:TOPIC[@CHILD]). Stream mode: reads a stream.");
        CLI::App& app = *app_ptr;
        Options o;
        cli::StreamOptions io;
        cli::add_input(app, io);
        cli::add_quiet(app, io);
        app.add_option("--gt", o.gt,
                       "ground-truth trajectory file (file mode); repeat with --est per sequence")
            ->allow_extra_args(false);
        app.add_option("--est", o.est, "estimated trajectory file (file mode), paired with the --gt in order")
            ->allow_extra_args(false);
        app.add_option("--gt-format", o.gt_format, "auto, tum, kitti, euroc")->capture_default_str();
        app.add_option("--est-format", o.est_format, "auto, tum, kitti, euroc")->capture_default_str();
        app.add_option("--gt-times", o.gt_times,
                       "times file (seconds, one a line) for a KITTI ground truth (once per --gt)")
            ->allow_extra_args(false);
        app.add_option("--est-times", o.est_times,
                       "times file (seconds, one a line) for a KITTI estimate (once per --est)")
            ->allow_extra_args(false);
        app.add_option("--max-dt", o.max_dt, "largest time difference of an associated pair, seconds")
            ->capture_default_str();
        app.add_option("--associate", o.associate,
                       "auto (frame in stream mode, nearest in file mode), frame (same frame id), nearest "
                       "(evo), greedy (TUM associate.py), interpolate, index")
            ->capture_default_str();
        app.add_option("--t-offset", o.t_offset,
                       "seconds added to the estimate's stamps before association (evo --t_offset)");
        app.add_option("--t-start", o.t_start,
                       "use the ground truth from this absolute stamp on, seconds (evo --t_start)");
        app.add_option("--t-end", o.t_end,
                       "use the ground truth up to this absolute stamp, seconds (evo --t_end)");
        app.add_option(
               "--poses", o.poses,
               "stream mode: auto (the final, optimised estimates when there are any, else the online "
               "ones), online, final")
            ->capture_default_str();
        app.add_option("--align", o.align, "se3, sim3, scale, posyaw (rpg: translation + yaw), origin, none")
            ->capture_default_str();
        app.add_option("--align-first", o.align_first, "estimate the alignment from the first N pairs only");
        app.add_option("--rpe-delta", o.rpe_delta, "RPE step")->capture_default_str();
        app.add_option("--rpe-unit", o.rpe_unit, "RPE step unit: f (frames), m, s, deg")
            ->capture_default_str();
        app.add_flag("--all-pairs", o.all_pairs, "RPE over every pair at the step, not consecutive ones");
        app.add_option("--project-to-plane", o.plane,
                       "xy, xz or yz: project both trajectories onto the plane after the alignment (evo)");
        app.add_flag("--kitti", o.kitti, "KITTI segment errors (100..800 m, and by speed)");
        app.add_flag(
            "--subtraj", o.subtraj,
            "rpg_trajectory_evaluation's relative errors over sub-trajectories of 10..50 % of the path");
        app.add_option("--subtraj-lengths", o.subtraj_lengths,
                       "sub-trajectory lengths: metres (5,10) or percentages of the path (10%,20%)");
        app.add_flag("--json", o.json, "print one JSON document (schema slamfuse.eval/1)");
        app.add_flag("--json-errors", o.json_errors,
                     "with --json: also the per-pair APE and RPE series (slam-compare's box plots)");
        app.add_option("--per-frame", o.per_frame, "write one CSV row per estimated frame to FILE");
        app.add_option(
            "--plot", o.plot_dir,
            "write figures (PNG and SVG) into DIR: top and side views, APE on the path, errors over "
            "time (docs/metrics.md)");
        app.add_option("--gnuplot", o.gnuplot, "the plotting program for --plot")->capture_default_str();
        app.add_option("--emit-stream", o.emit,
                       "stream mode: forward the stream with metric records to FILE or -");
        app.add_option("--fail-ape", o.fail_ape, "failure when a frame's APE exceeds M metres");
        app.add_option("--fail-rpe", o.fail_rpe, "failure when a frame's RPE exceeds M metres");
        app.add_option("--fail-stuck", o.fail_stuck, "failure when the pose is unchanged for N frames");
        app.add_option("--fail-time", o.fail_time,
                       "failure when a frame takes more than S seconds to compute");
        app.add_flag("--no-fail-events", o.no_fail_events,
                     "do not count crash/lost/timeout/error events as failure");
        app.add_flag("--check", o.check, "exit with 1 when a failure criterion is met");
        app.add_flag("--no-input-metrics", o.no_inputs, "stream mode: skip image, depth and LiDAR metrics");
        app.add_option("--orb-features", o.orb_features, "most ORB keypoints counted per image")
            ->capture_default_str();

        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        const bool file = !o.gt.empty() || !o.est.empty();
        if (file && (o.gt.empty() || o.est.empty())) throw UsageError("file mode needs both --gt and --est");
        if (o.gt.size() != o.est.size())
            throw UsageError("give one --est per --gt (" + std::to_string(o.gt.size()) + " --gt, " +
                             std::to_string(o.est.size()) + " --est)");
        for (const auto* times : {&o.gt_times, &o.est_times})
            if (!times->empty() && times->size() != o.gt.size())
                throw UsageError("give --gt-times and --est-times once per --gt/--est pair, or not at all");
        if (file && !o.emit.empty()) throw UsageError("--emit-stream needs stream mode (no --gt/--est)");
        if (!o.plot_dir.empty() && o.gt.size() > 1)
            throw UsageError("--plot takes one --gt/--est pair (run slam-eval once a sequence)");
        if (o.gt.size() > 1 &&
            (!o.per_frame.empty() || o.check || o.fail_ape || o.fail_rpe || o.fail_stuck || o.fail_time))
            throw UsageError("--per-frame, --check and --fail-* need a single --gt/--est pair");
        const eval::StreamEvalConfig config = config_of(o);

        eval::Summary summary = file ? file_mode(o, config) : stream_mode(o, config, io, argc, argv);
        summary.provenance = {"slam-eval", kVersion, o.associate,
                              file ? input_files(o) : std::vector<eval::InputFile>{}};
        summary.keep_errors = o.json_errors;
        for (const auto& w : summary.warnings)
            cli::warn(w);
        if (!o.per_frame.empty()) {
            try {
                eval::write_frames_csv(o.per_frame, summary.frames);
            } catch (const std::runtime_error& e) {
                throw Failure(e.what());
            }
        }
        const std::string text = o.json ? eval::to_json(summary) : eval::to_table(summary);
        std::FILE* out = o.emit == "-" ? stderr : stdout;
        std::fputs(text.c_str(), out);
        std::fflush(out);
        if (!o.plot_dir.empty()) {
            if (!summary.trajectory)
                throw Failure("--plot: nothing to plot: the input has no ground truth or no estimates");
            try {
                plot::write_eval_plots(
                    o.plot_dir, *summary.trajectory,
                    {o.gnuplot, file ? std::filesystem::path(o.est[0]).filename().string() + " against " +
                                           std::filesystem::path(o.gt[0]).filename().string()
                                     : "stream"});
            } catch (const std::runtime_error& e) {
                throw Failure(std::string("--plot: ") + e.what());
            }
        }
        if (o.check && summary.failure.failed) return kFailure;
        return kOk;
    });
}
