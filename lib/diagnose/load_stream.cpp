#include "diagnose/load.hpp"
#include "diagnose/thumbnails.hpp"

#include "stream/error.hpp"
#include "stream/pixels.hpp"
#include "stream/reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

namespace slamfuse::diagnose {

using stream::RecordType;

std::vector<std::string> perturbation_kinds(const std::string& description) {
    std::vector<std::string> kinds;
    std::size_t start = 0;
    while (start < description.size()) {
        std::size_t end = description.find(';', start);
        if (end == std::string::npos) end = description.size();
        const std::string part = description.substr(start, end - start);
        const std::string kind = part.substr(0, part.find('('));
        if (!kind.empty()) kinds.push_back(kind);
        start = end + 1;
    }
    return kinds;
}

std::vector<std::string> metric_names(const RunData& run) {
    std::set<std::string> names;
    for (const FrameData& f : run.frames)
        for (const auto& [k, v] : f.inputs)
            names.insert(k);
    return {names.begin(), names.end()};
}

namespace {

struct Pending {
    std::map<std::uint64_t, FrameData> frames;
    std::map<std::uint64_t, std::array<double, 7>> est, est_final;
    std::set<std::string> perturbed_kinds;
    std::set<std::uint64_t> metric_frames;
    int gt_sensor = -1, camera = -1, lidar = -1;
};

FrameData& frame_of(Pending& p, const stream::Record& r) {
    FrameData& f = p.frames[r.header.frame_id];
    f.frame = r.header.frame_id;
    if (f.stamp_ns == 0) f.stamp_ns = r.header.stamp_ns;
    return f;
}

std::array<double, 7> pose_of(const stream::Record& r) {
    const stream::Pose pose = stream::decode<stream::PoseRecord>(r).pose;
    return {pose.t[0], pose.t[1], pose.t[2], pose.q[0], pose.q[1], pose.q[2], pose.q[3]};
}

void take(RunData& run, Pending& p, const stream::Reader& reader, const stream::Record& r,
          const LoadConfig& config) {
    switch (r.type()) {
    case RecordType::Provenance: {
        const auto prov = stream::decode<stream::Provenance>(r);
        std::vector<std::string> words{prov.tool};
        words.insert(words.end(), prov.args.begin(), prov.args.end());
        run.stages.push_back(words);
        break;
    }
    case RecordType::SensorInfo: {
        const stream::SensorInfo& s = reader.sensor(r.header.sensor_id);
        if (s.kind == stream::SensorKind::Estimate && run.algorithm.empty()) run.algorithm = s.algorithm;
        break;
    }
    case RecordType::Metric: {
        ++run.metric_records;
        FrameData& f = frame_of(p, r);
        p.metric_frames.insert(f.frame);
        for (const auto& [k, v] : stream::decode<stream::Metric>(r).values) {
            if (k == "ape")
                f.ape = v;
            else if (k == "rpe")
                f.rpe = v;
            else if (k == "compute_ms")
                f.compute_ms = v;
            else
                f.inputs[k] = v;
        }
        break;
    }
    case RecordType::Timing: {
        FrameData& f = frame_of(p, r);
        const auto timing = stream::decode<stream::Timing>(r);
        if (!std::isfinite(f.compute_ms)) f.compute_ms = static_cast<double>(timing.wall_ns) / 1e6;
        if (timing.peak_rss_bytes > 0)
            run.peak_rss_mb = std::max(run.peak_rss_mb.value_or(0.0),
                                       static_cast<double>(timing.peak_rss_bytes) / (1024.0 * 1024.0));
        break;
    }
    case RecordType::EstimatedPose: {
        ++run.estimate_records;
        const bool final = (stream::decode<stream::PoseRecord>(r).flags & stream::kPoseFinal) != 0;
        (final ? p.est_final : p.est)[r.header.frame_id] = pose_of(r);
        frame_of(p, r);
        break;
    }
    case RecordType::GroundTruthPose: {
        if (p.gt_sensor < 0) p.gt_sensor = r.header.sensor_id;
        if (r.header.sensor_id != p.gt_sensor) break;
        ++run.ground_truth_records;
        const auto q = pose_of(r);
        FrameData& f = frame_of(p, r);
        f.gt = {q[0], q[1], q[2]};
        f.gt_q = {q[3], q[4], q[5], q[6]};
        break;
    }
    case RecordType::Event: {
        const auto e = stream::decode<stream::Event>(r);
        run.events.push_back({r.header.frame_id, r.header.stamp_ns, stream::to_string(e.kind), e.message});
        break;
    }
    case RecordType::Perturbation: {
        const auto pert = stream::decode<stream::Perturbation>(r);
        FrameData& f = frame_of(p, r);
        f.perturbation += (f.perturbation.empty() ? "" : ";") + stream::to_string(pert);
        f.inputs["perturbed_" + pert.kind] = 1;
        p.perturbed_kinds.insert(pert.kind);
        break;
    }
    case RecordType::Image: {
        const auto image = stream::decode<stream::Image>(r);
        if (image.format == stream::PixelFormat::Depth16 || image.format == stream::PixelFormat::Depth32F ||
            image.format == stream::PixelFormat::Mono16)
            break;
        if (p.camera < 0) p.camera = r.header.sensor_id;
        if (r.header.sensor_id != p.camera) break;
        ++run.image_records;
        stream::PixelBuffer pixels;
        run.thumbnails[r.header.frame_id] = {
            reader.sensor(r.header.sensor_id).name,
            encode_thumbnail(stream::pixels(image, pixels, r.offset), config.thumbnail_width)};
        break;
    }
    case RecordType::PointCloud: {
        if (p.lidar < 0) p.lidar = r.header.sensor_id;
        if (r.header.sensor_id != p.lidar) break;
        ++run.scan_records;
        run.scans[r.header.frame_id] = {
            reader.sensor(r.header.sensor_id).name,
            top_view_points(stream::decode<stream::PointCloud>(r), config.scan_points)};
        break;
    }
    default:
        break;
    }
}

/// The frames of the series: those with metric records, else those with estimates, else every frame.
void finish(RunData& run, Pending& p) {
    const auto& est = p.est_final.empty() ? p.est : p.est_final;
    for (const auto& [id, pose] : est) {
        FrameData& f = p.frames[id];
        f.est = {pose[0], pose[1], pose[2]};
        f.est_q = {pose[3], pose[4], pose[5], pose[6]};
    }
    for (auto& [id, f] : p.frames) {
        const bool keep = !p.metric_frames.empty() ? p.metric_frames.count(id) > 0
                          : !est.empty()           ? est.count(id) > 0
                                                   : true;
        if (!keep) continue;
        for (const std::string& kind : p.perturbed_kinds)
            f.inputs.try_emplace("perturbed_" + kind, 0.0);
        run.frames.push_back(f);
    }
}

} // namespace

RunData load_stream(stream::Reader& reader, const LoadConfig& config) {
    RunData run;
    run.source = "stream";
    Pending p;
    std::uint64_t last_frame = 0;
    try {
        while (const stream::Record* r = reader.next()) {
            if (r->header.frame_id != stream::kNoFrame) last_frame = r->header.frame_id;
            take(run, p, reader, *r, config);
            if (r->type() == RecordType::Event && r->header.frame_id == stream::kNoFrame)
                run.events.back().frame = last_frame;
        }
    } catch (const stream::StreamError& e) {
        run.fault = e.what();
    }
    run.dataset = reader.info().dataset;
    run.sequence = reader.info().sequence;
    finish(run, p);
    return run;
}

} // namespace slamfuse::diagnose
