#include "datasets/export/export.hpp"
#include "errors/errors.hpp"

#include "datasets/common/image_file.hpp"
#include "datasets/common/pcd.hpp"
#include "datasets/common/text.hpp"
#include "geometry/se3.hpp"
#include "stream/pixels.hpp"

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

namespace fs = std::filesystem;

namespace slamfuse::datasets {

std::pair<std::uint64_t, std::uint64_t> parse_frame_range(const std::string& text) {
    unsigned long long a = 0, b = 0;
    if (std::sscanf(text.c_str(), "%llu:%llu", &a, &b) != 2 || b < a)
        throw UsageError("--frames wants A:B with A <= B, not '" + text + "'");
    return {a, b};
}

std::string cloud_file_name(std::uint64_t frame, std::int64_t stamp_ns) {
    const std::int64_t sec =
        stamp_ns >= 0 ? stamp_ns / 1'000'000'000 : -((-stamp_ns + 999'999'999) / 1'000'000'000);
    char name[64];
    std::snprintf(name, sizeof name, "%06llu-%lld_%09lld.pcd", static_cast<unsigned long long>(frame),
                  static_cast<long long>(sec), static_cast<long long>(stamp_ns - sec * 1'000'000'000));
    return name;
}

ExportReport export_stream(stream::Reader& reader, const ExportOptions& o) {
    if (o.what != "gt" && o.what != "est") throw UsageError("--what must be gt or est, not '" + o.what + "'");
    const auto pose_type =
        o.what == "gt" ? stream::RecordType::GroundTruthPose : stream::RecordType::EstimatedPose;
    std::map<std::uint16_t, geometry::Trajectory> per_frame, final_poses;
    std::map<std::string, std::size_t> images_of_sensor;
    ExportReport report;
    stream::PixelBuffer pixels;
    while (const stream::Record* r = reader.next()) {
        const auto t = r->type();
        if (t == pose_type) {
            const auto p = stream::decode<stream::PoseRecord>(*r);
            auto& traj = (p.flags & stream::kPoseFinal) ? final_poses[r->header.sensor_id]
                                                        : per_frame[r->header.sensor_id];
            traj.stamps_ns.push_back(r->header.stamp_ns);
            traj.poses.push_back(geometry::from_stream(p.pose));
        } else if (!o.images_dir.empty() &&
                   (t == stream::RecordType::Image || t == stream::RecordType::Depth) &&
                   r->header.frame_id >= o.first_frame && r->header.frame_id <= o.last_frame) {
            const std::string& name = reader.sensor(r->header.sensor_id).name;
            if (!o.image_sensors.empty() &&
                std::find(o.image_sensors.begin(), o.image_sensors.end(), name) == o.image_sensors.end())
                continue;
            const std::string dir = join(o.images_dir, name);
            fs::create_directories(dir);
            char file[32];
            std::snprintf(file, sizeof file, "%06llu.png",
                          static_cast<unsigned long long>(r->header.frame_id));
            write_png(join(dir, file), stream::pixels(*r, pixels));
            ++report.images;
        } else if (!o.clouds_dir.empty() && t == stream::RecordType::PointCloud &&
                   r->header.frame_id >= o.first_frame && r->header.frame_id <= o.last_frame) {
            const std::string dir = join(o.clouds_dir, reader.sensor(r->header.sensor_id).name);
            fs::create_directories(dir);
            write_pcd(join(dir, cloud_file_name(r->header.frame_id, r->header.stamp_ns)),
                      stream::decode<stream::PointCloud>(*r).points);
            ++report.clouds;
        }
    }
    if (o.output.empty()) return report;

    // Which pose sensor: by name, or the only one that has poses of the kind asked for.
    std::vector<std::uint16_t> candidates;
    for (const auto& [id, s] : reader.sensors()) {
        const bool kind = o.what == "gt" ? s.kind == stream::SensorKind::GroundTruth
                                         : s.kind == stream::SensorKind::Estimate;
        if (kind && (o.sensor.empty() || s.name == o.sensor) &&
            (per_frame.contains(id) || final_poses.contains(id)))
            candidates.push_back(id);
    }
    if (candidates.empty())
        throw DatasetError("the stream has no " + std::string(o.what == "gt" ? "ground-truth" : "estimated") +
                           " poses" + (o.sensor.empty() ? "" : " of a sensor '" + o.sensor + "'"));
    if (candidates.size() > 1) {
        std::string names;
        for (auto id : candidates)
            names += " " + reader.sensor(id).name;
        throw DatasetError("several pose sensors (" + names.substr(1) + "): choose one with --sensor");
    }
    const std::uint16_t id = candidates[0];
    report.sensor = reader.sensor(id).name;
    report.final_estimates = final_poses.contains(id);
    geometry::Trajectory traj = report.final_estimates ? final_poses[id] : per_frame[id];
    traj.source = "stream";
    report.poses = traj.size();
    try {
        if (o.output == "-") {
            switch (o.format) {
            case geometry::TrajectoryFormat::Kitti:
                geometry::write_kitti(std::cout, traj);
                break;
            case geometry::TrajectoryFormat::Euroc:
                geometry::write_euroc(std::cout, traj);
                break;
            default:
                geometry::write_tum(std::cout, traj);
                break;
            }
            std::cout.flush();
        } else {
            geometry::write_trajectory(
                o.output, traj,
                o.format == geometry::TrajectoryFormat::Auto ? geometry::TrajectoryFormat::Tum : o.format,
                o.times);
        }
    } catch (const geometry::TrajectoryError& e) {
        throw DatasetError(e.what());
    }
    return report;
}

} // namespace slamfuse::datasets
