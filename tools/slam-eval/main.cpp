// slam-eval: trajectory metrics (APE, RPE, KITTI), input and run metrics, failure detection.
#include "bag/bag.hpp"
#include "bag/trajectory.hpp"
#include "cli/options.hpp"
#include "eval/stream_eval.hpp"
#include "geometry/trajectory_io.hpp"
#include "stream/error.hpp"
#include "stream/reader.hpp"
#include "stream/stage.hpp"

#include <cstdio>
#include <memory>

using namespace slamfuse;

namespace {

struct Options {
    std::string gt, est, gt_format = "auto", est_format = "auto", gt_times, est_times;
    std::string associate = "auto", align = "se3", rpe_unit = "f";
    double max_dt = 0.01, rpe_delta = 1;
    long align_first = -1;
    bool all_pairs = false, kitti = false, json = false, check = false, no_inputs = false,
         no_fail_events = false;
    std::string per_frame, emit;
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
        c.trajectory.rpe.delta = o.rpe_delta;
        c.trajectory.rpe.unit = eval::delta_unit_from_string(o.rpe_unit);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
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

eval::Summary file_mode(const Options& o, const eval::StreamEvalConfig& c) {
    eval::Summary s;
    s.mode = "file";
    s.gt_source = o.gt;
    s.est_source = o.est;
    const geometry::Trajectory gt = read(o.gt, o.gt_format, o.gt_times, s.warnings);
    const geometry::Trajectory est = read(o.est, o.est_format, o.est_times, s.warnings);
    try {
        s.trajectory = eval::evaluate_trajectory(gt, est, c.trajectory);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    } catch (const std::runtime_error& e) {
        throw Failure(e.what());
    }
    for (auto& w : s.trajectory->warnings)
        s.warnings.push_back(w);
    s.frames = eval::frame_rows(*s.trajectory, est);
    s.failure = eval::detect_failure(s.frames, est.poses, {}, c.failure);
    return s;
}

eval::Summary stream_mode(const Options& o, const eval::StreamEvalConfig& c, const cli::StreamOptions& io,
                          int argc, char** argv) {
    stream::Reader reader(cli::open_input(io.input, io.force));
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
        eval::Summary summary = eval::evaluate_stream(reader, c, output.get());
        if (file) file->commit();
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
        app.add_option("--gt", o.gt, "ground-truth trajectory file (file mode)");
        app.add_option("--est", o.est, "estimated trajectory file (file mode)");
        app.add_option("--gt-format", o.gt_format, "auto, tum, kitti, euroc")->capture_default_str();
        app.add_option("--est-format", o.est_format, "auto, tum, kitti, euroc")->capture_default_str();
        app.add_option("--gt-times", o.gt_times, "times file (seconds, one a line) for a KITTI ground truth");
        app.add_option("--est-times", o.est_times, "times file (seconds, one a line) for a KITTI estimate");
        app.add_option("--max-dt", o.max_dt, "largest time difference of an associated pair, seconds")
            ->capture_default_str();
        app.add_option("--associate", o.associate,
                       "auto (frame in stream mode, nearest in file mode), frame (same frame id), nearest "
                       "(evo), greedy (TUM associate.py), interpolate, index")
            ->capture_default_str();
        app.add_option("--align", o.align, "se3, sim3, scale, origin, none")->capture_default_str();
        app.add_option("--align-first", o.align_first, "estimate the alignment from the first N pairs only");
        app.add_option("--rpe-delta", o.rpe_delta, "RPE step")->capture_default_str();
        app.add_option("--rpe-unit", o.rpe_unit, "RPE step unit: f (frames), m, s, deg")
            ->capture_default_str();
        app.add_flag("--all-pairs", o.all_pairs, "RPE over every pair at the step, not consecutive ones");
        app.add_flag("--kitti", o.kitti, "KITTI segment errors (100..800 m)");
        app.add_flag("--json", o.json, "print one JSON document (schema slamfuse.eval/1)");
        app.add_option("--per-frame", o.per_frame, "write one CSV row per estimated frame to FILE");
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
        if (file && !o.emit.empty()) throw UsageError("--emit-stream needs stream mode (no --gt/--est)");
        const eval::StreamEvalConfig config = config_of(o);

        const eval::Summary summary = file ? file_mode(o, config) : stream_mode(o, config, io, argc, argv);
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
        if (o.check && summary.failure.failed) return kFailure;
        return kOk;
    });
}
