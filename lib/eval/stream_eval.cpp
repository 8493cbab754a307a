#include "eval/stream_eval.hpp"

#include "eval/input_metrics.hpp"
#include "eval/stats.hpp"
#include "geometry/trajectory_io.hpp"
#include "stream/pixels.hpp"
#include "stream/reader.hpp"
#include "stream/stage.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace slamfuse::eval {

namespace {

/// Everything gathered per frame while reading.
struct FrameData {
    std::int64_t stamp_ns = 0; // of the frame's first input record
    std::map<std::string, double> inputs;
    std::string perturbation;
    double compute_ms = kNaN;
};

struct Collected {
    geometry::Trajectory gt, est, est_final;
    std::vector<std::uint64_t> gt_frames, est_frames, est_final_frames;
    std::map<std::uint64_t, FrameData> frames;
    std::map<std::string, std::vector<double>> input_values;
    std::vector<double> compute_ms, transport_ms, cpu_ms;
    std::int64_t peak_rss = -1;
    std::vector<EventSeen> events;
    int gt_sensor = -1;
    int first_camera = -1;
    std::size_t normalised = 0; // poses whose quaternion was off norm 1 by more than kQuaternionNormWarn
    stream::PixelBuffer pixels; // an encoded image's decoded pixels, reused record after record
};

/// Checks a pose record as the file readers check a line: stamps increasing, a finite position, a
/// quaternion of norm 1 (off by more than kQuaternionNormWarn: normalised and counted in `fixed`; by more
/// than kQuaternionNormLimit: an error).
void add_pose(geometry::Trajectory& t, std::vector<std::uint64_t>& frames, const stream::Record& r,
              std::size_t& fixed) {
    const auto p = stream::decode<stream::PoseRecord>(r);
    const std::string what =
        std::string(r.type() == stream::RecordType::GroundTruthPose ? "ground-truth" : "estimated") +
        " pose at byte " + std::to_string(r.offset) + ": ";
    if (!t.stamps_ns.empty() && r.header.stamp_ns <= t.stamps_ns.back())
        throw std::runtime_error(what + "stamp " + geometry::format_seconds(r.header.stamp_ns) +
                                 " s not after the previous one");
    const auto& q = p.pose.q;
    const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
    const auto& x = p.pose.t;
    if (!(std::abs(norm - 1.0) <= geometry::kQuaternionNormLimit) || !std::isfinite(x[0] + x[1] + x[2]))
        throw std::runtime_error(what + "quaternion norm " + std::to_string(norm) +
                                 " is not 1, or the position is not finite");
    fixed += std::abs(norm - 1.0) > geometry::kQuaternionNormWarn;
    t.stamps_ns.push_back(r.header.stamp_ns);
    t.poses.push_back(geometry::from_stream(p.pose));
    frames.push_back(r.header.frame_id);
}

void add_input(Collected& c, const stream::Record& r, const std::string& name, double v) {
    FrameData& f = c.frames[r.header.frame_id];
    if (f.inputs.empty()) f.stamp_ns = r.header.stamp_ns;
    f.inputs[name] = v;
    c.input_values[name].push_back(v);
}

void collect(Collected& c, const stream::Reader& reader, const stream::Record& r,
             const StreamEvalConfig& config) {
    using stream::RecordType;
    const std::uint64_t frame = r.header.frame_id;
    switch (r.type()) {
    case RecordType::GroundTruthPose:
        if (c.gt_sensor < 0) c.gt_sensor = r.header.sensor_id;
        if (r.header.sensor_id == c.gt_sensor) add_pose(c.gt, c.gt_frames, r, c.normalised);
        break;
    case RecordType::EstimatedPose: {
        const auto p = stream::decode<stream::PoseRecord>(r);
        if (p.flags & stream::kPoseFinal)
            add_pose(c.est_final, c.est_final_frames, r, c.normalised);
        else
            add_pose(c.est, c.est_frames, r, c.normalised);
        break;
    }
    case RecordType::Timing: {
        const auto t = stream::decode<stream::Timing>(r);
        const double ms = static_cast<double>(t.wall_ns) / 1e6;
        c.compute_ms.push_back(ms);
        c.transport_ms.push_back(static_cast<double>(t.transport_ns) / 1e6);
        c.cpu_ms.push_back(static_cast<double>(t.cpu_ns) / 1e6);
        c.frames[frame].compute_ms = ms;
        c.peak_rss = std::max(c.peak_rss, t.peak_rss_bytes);
        break;
    }
    case RecordType::Event: {
        const auto e = stream::decode<stream::Event>(r);
        c.events.push_back({frame, r.header.stamp_ns, stream::to_string(e.kind), e.message});
        break;
    }
    case RecordType::Perturbation: {
        std::string& s = c.frames[frame].perturbation;
        if (!s.empty()) s += ';';
        s += stream::to_string(stream::decode<stream::Perturbation>(r));
        break;
    }
    case RecordType::Image: {
        if (!config.input_metrics) break;
        const auto image = stream::decode<stream::Image>(r);
        if (image.format == stream::PixelFormat::Depth16 || image.format == stream::PixelFormat::Depth32F ||
            image.format == stream::PixelFormat::Mono16)
            break;
        if (c.first_camera < 0) c.first_camera = r.header.sensor_id;
        const std::string prefix =
            r.header.sensor_id == c.first_camera ? "" : reader.sensor(r.header.sensor_id).name + "_";
        const ImageMetrics m = image_metrics(stream::pixels(image, c.pixels, r.offset), config.orb_features);
        add_input(c, r, prefix + "brightness", m.brightness);
        add_input(c, r, prefix + "contrast", m.contrast);
        add_input(c, r, prefix + "sharpness", m.sharpness);
        add_input(c, r, prefix + "keypoints", m.keypoints);
        break;
    }
    case RecordType::Depth:
        if (config.input_metrics)
            add_input(c, r, "depth_valid_ratio", depth_valid_ratio(stream::pixels(r, c.pixels)));
        break;
    case RecordType::PointCloud:
        if (config.input_metrics) {
            const CloudMetrics m = cloud_metrics(stream::decode<stream::PointCloud>(r));
            add_input(c, r, "lidar_points", m.points);
            add_input(c, r, "lidar_mean_range", m.mean_range);
        }
        break;
    default:
        break;
    }
}

} // namespace

Summary evaluate_stream(stream::Reader& reader, const StreamEvalConfig& config, stream::StageOutput* emit) {
    Collected c;
    c.gt.source = "stream ground truth";
    c.est.source = c.est_final.source = "stream estimates";
    StreamSeen seen;
    std::uint64_t last_frame = 0;
    while (const stream::Record* r = reader.next()) {
        if (emit) emit->forward(*r);
        ++seen.records;
        ++seen.by_type[stream::type_name(r->header.type)];
        if (r->header.frame_id != stream::kNoFrame) last_frame = r->header.frame_id;
        collect(c, reader, *r, config);
        if (config.on_record) config.on_record(*r);
        if (r->type() == stream::RecordType::Event && r->header.frame_id == stream::kNoFrame)
            c.events.back().frame = last_frame;
    }
    for (const auto& [id, s] : reader.sensors()) {
        seen.sensors.push_back(std::to_string(id) + " " + s.name + " (" + stream::to_string(s.kind) + ")");
        if (s.kind == stream::SensorKind::Estimate && !s.algorithm.empty())
            seen.algorithms.push_back(s.algorithm);
    }
    seen.dataset = reader.info().dataset;
    seen.sequence = reader.info().sequence;
    for (const auto& [frame, f] : c.frames)
        if (!f.perturbation.empty() && seen.perturbations.size() < 8 &&
            std::find(seen.perturbations.begin(), seen.perturbations.end(), f.perturbation) ==
                seen.perturbations.end())
            seen.perturbations.push_back(f.perturbation);

    Summary summary;
    summary.mode = "stream";
    summary.settings = config.trajectory;
    summary.stream = seen;
    if (c.normalised > 0)
        summary.warnings.push_back(std::to_string(c.normalised) +
                                   " poses had a quaternion of norm off 1 by more than 1e-3: normalised");
    if (config.poses == PoseChoice::Final && c.est_final.empty())
        throw std::invalid_argument("the stream has no final estimates (--poses final)");
    const bool use_final =
        config.poses == PoseChoice::Final || (config.poses == PoseChoice::Auto && !c.est_final.empty());
    const geometry::Trajectory& est = use_final ? c.est_final : c.est;
    const std::vector<std::uint64_t>& est_frames = use_final ? c.est_final_frames : c.est_frames;
    if (use_final)
        summary.warnings.push_back("evaluating the " + std::to_string(est.size()) +
                                   " final (optimised) estimates");
    else if (!c.est_final.empty())
        summary.warnings.push_back("evaluating the " + std::to_string(est.size()) +
                                   " online estimates (the " + std::to_string(c.est_final.size()) +
                                   " final ones left out)");

    if (!est.empty() && !c.gt.empty()) {
        // A run too short to evaluate (a crash after two frames) still gets its failure detected and its
        // stream forwarded complete: the trajectory metrics are skipped with a warning.
        try {
            TrajectoryConfig by_time = config.trajectory;
            geometry::Trajectory gt = c.gt;
            if (by_time.associate.method == Association::Frame) {
                if (by_time.t_offset_ns != 0)
                    throw std::invalid_argument("a time offset needs association by time, not by frame id");
                std::size_t unmatched = 0;
                gt = ground_truth_of_frames(c.gt, c.gt_frames, est, est_frames, unmatched);
                by_time.associate = {Association::Nearest, 0.0};
                if (unmatched > 0)
                    summary.warnings.push_back(
                        std::to_string(unmatched) +
                        " estimates are of frames without ground truth: not evaluated");
            }
            summary.trajectory = evaluate_trajectory(gt, est, by_time);
            summary.frames = frame_rows(*summary.trajectory, est, est_frames);
            for (auto& w : summary.trajectory->warnings)
                summary.warnings.push_back(w);
        } catch (const std::runtime_error& e) {
            summary.trajectory.reset();
            summary.warnings.push_back(std::string("no trajectory metrics: ") + e.what());
        }
    } else {
        summary.warnings.push_back(est.empty()
                                       ? "the stream has no estimated poses: no trajectory metrics"
                                       : "the stream has no ground-truth poses: no trajectory metrics");
    }
    if (!summary.trajectory) {
        for (std::size_t i = 0; i < est.size(); ++i)
            summary.frames.push_back({est.stamps_ns[i], est_frames[i], kNaN, kNaN, {}, {}, kNaN});
    }
    for (FrameRow& row : summary.frames) {
        const auto it = c.frames.find(row.frame);
        if (it == c.frames.end()) continue;
        row.inputs = it->second.inputs;
        row.perturbation = it->second.perturbation;
        row.compute_ms = it->second.compute_ms;
    }
    if (!c.compute_ms.empty()) {
        summary.timing = timing_summary(c.compute_ms);
        // Left NaN when no frame recorded any (an in-process run moves nothing).
        const auto median_p95 = [](const std::vector<double>& ms) {
            const bool recorded = std::any_of(ms.begin(), ms.end(), [](double v) { return v > 0; });
            return recorded ? MedianP95{percentile(ms, 50), percentile(ms, 95)} : MedianP95{};
        };
        summary.timing->transport = median_p95(c.transport_ms);
        summary.timing->cpu = median_p95(c.cpu_ms);
    }
    if (c.peak_rss >= 0) summary.peak_rss_mb = static_cast<double>(c.peak_rss) / (1024.0 * 1024.0);
    for (const auto& [name, values] : c.input_values)
        summary.input_metrics[name] = statistics(values);
    std::map<std::string, std::vector<double>> perturbed;
    for (const auto& [frame, data] : c.frames)
        if (!data.perturbation.empty())
            for (const auto& [name, v] : data.inputs)
                perturbed[name].push_back(v);
    for (const auto& [name, values] : perturbed)
        summary.perturbed_input_metrics[name] = statistics(values);
    summary.events = c.events;
    summary.failure = detect_failure(summary.frames, est.poses, c.events, config.failure);

    if (emit) {
        // One metric record per frame, in frame order: the estimated frames with their errors, and the
        // frames the algorithm gave no pose for (lost) with their input metrics alone.
        std::map<std::uint64_t, FrameRow> rows;
        for (const auto& [frame, data] : c.frames)
            if (!data.inputs.empty()) rows[frame] = {data.stamp_ns, frame, kNaN, kNaN, data.inputs, {}, kNaN};
        for (const FrameRow& row : summary.frames)
            rows[row.frame] = row;
        for (const auto& [frame, row] : rows) {
            stream::Metric m;
            const auto put = [&](const std::string& k, double v) {
                if (std::isfinite(v)) m.values.emplace_back(k, v);
            };
            put("ape", row.ape);
            put("rpe", row.rpe);
            for (const auto& [k, v] : row.inputs)
                put(k, v);
            put("compute_ms", row.compute_ms);
            emit->writer().write(stream::RecordMeta{stream::kNoSensor, row.frame, row.stamp_ns}, m);
        }
        emit->finish();
    }
    return summary;
}

} // namespace slamfuse::eval
