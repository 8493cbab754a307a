#include "datasets/readers/extracted.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/pcd.hpp"
#include "datasets/common/sensors.hpp"
#include "datasets/common/timed_files.hpp"
#include "datasets/common/timed_frames.hpp"
#include "geometry/se3.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace slamfuse::datasets {

namespace {

/// Files of the first existing folder of `dirs` with one of `exts`, sorted by stamp.
struct StampedFiles {
    std::string dir;
    std::vector<std::string> files;
    std::vector<std::int64_t> stamps;
};

StampedFiles find_files(const std::string& root, const std::vector<std::string>& dirs,
                        const std::vector<std::string>& exts) {
    StampedFiles s;
    for (const auto& d : dirs)
        if (is_dir(join(root, d))) {
            s.dir = join(root, d);
            break;
        }
    if (s.dir.empty()) return s;
    std::vector<std::pair<std::int64_t, std::string>> list;
    for (const auto& ext : exts)
        for (const auto& f : list_files(s.dir, ext))
            list.emplace_back(stamp_from_file_name(f), f);
    std::sort(list.begin(), list.end());
    for (const auto& [t, f] : list) {
        if (!s.stamps.empty() && s.stamps.back() == t)
            throw DatasetError(f + ": the same stamp as " + s.files.back());
        s.stamps.push_back(t);
        s.files.push_back(f);
    }
    return s;
}

/// Newer College's `sec,nsec,x,y,z,qx,qy,qz,qw` rows, or a TUM/EuRoC file through lib/geometry.
geometry::Trajectory read_extracted_groundtruth(const std::string& path) {
    require_file(path, "ground-truth file");
    std::string first;
    std::getline(std::ifstream(path) >> std::ws, first);
    if (first.find("nsec") == std::string::npos) return read_ground_truth(path);
    geometry::Trajectory t;
    t.source = path;
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != 9) throw DatasetError(at(path, l.number) + ": expected sec,nsec,x,y,z,qx,qy,qz,qw");
        const auto v = parse_numbers(l, path);
        const std::int64_t sec = stamp_at(parse_int_ns, f[0], path, l.number);
        const std::int64_t nsec = stamp_at(parse_int_ns, f[1], path, l.number);
        t.stamps_ns.push_back(sec * 1'000'000'000 + nsec);
        t.poses.push_back(
            geometry::make_pose({v[2], v[3], v[4]}, Eigen::Quaterniond(v[8], v[5], v[6], v[7])));
        t.lines.push_back(l.number);
    }
    require_increasing(t.stamps_ns, path);
    if (t.empty()) throw DatasetError(path + ": no poses");
    return t;
}

} // namespace

std::int64_t stamp_from_file_name(const std::string& path) {
    const std::string stem = fs::path(path).stem().string();
    static const std::regex pair(R"((\d+)([._])(\d+)$)"), one(R"((\d+)$)");
    std::smatch m;
    try {
        if (std::regex_search(stem, m, pair)) {
            if (m[2] == ".") return parse_seconds_ns(m[1].str() + "." + m[3].str());
            return parse_int_ns(m[1]) * 1'000'000'000 + parse_int_ns(m[3]);
        }
        if (std::regex_search(stem, m, one)) {
            const std::int64_t v = parse_int_ns(m[1]);
            return v >= 1'000'000'000'000'000 ? v : v * 1'000'000'000;
        }
    } catch (const std::invalid_argument&) {
    }
    throw DatasetError(path + ": no timestamp in the file name (SEC_NSEC, SEC.FRACTION or NS)");
}

namespace {

/// The scans, images and ground truth of the folder, and the frames they make.
struct ExtractedPlan {
    StampedFiles scans, images;
    geometry::Trajectory gt;
    std::string gt_file;
    FramePlan frames;
};

/// The data sensors that have files, scans first (the order of FramePlan::pick).
std::vector<const StampedFiles*> data_sensors(const ExtractedPlan& p) {
    std::vector<const StampedFiles*> data;
    if (!p.scans.files.empty()) data.push_back(&p.scans);
    if (!p.images.files.empty()) data.push_back(&p.images);
    return data;
}

ExtractedPlan plan(const RosbagOptions& o, ConvertReport& report) {
    ExtractedPlan p;
    p.scans = find_files(o.path, {"ouster_scan", "lidar", "pcd", "velodyne"}, {".pcd"});
    p.images = find_files(o.path, {"images", "cam0", "infra1", "camera", "left"}, {".png", ".jpg"});
    if (p.scans.files.empty() && p.images.files.empty())
        throw DatasetError(o.path +
                           ": no PCD scans (ouster_scan/, lidar/, pcd/, velodyne/) or images (images/, "
                           "cam0/, infra1/, camera/, left/)");
    p.gt_file = o.groundtruth.empty() ? join(o.path, "groundtruth.csv") : o.groundtruth;
    if (!o.groundtruth.empty() || is_file(p.gt_file))
        p.gt = read_extracted_groundtruth(p.gt_file);
    else
        report.warnings.push_back(p.gt_file + ": missing (and no --groundtruth); no ground truth");

    std::vector<std::vector<std::int64_t>> stamps;
    for (const auto* d : data_sensors(p))
        stamps.push_back(d->stamps);
    p.frames = plan_frames(stamps, o.sync_hz, o.path, report);
    return p;
}

stream::StreamInfo stream_info(const RosbagOptions& o, const ExtractedPlan& p) {
    stream::StreamInfo info;
    info.dataset = o.dataset;
    info.sequence = fs::path(o.path).lexically_normal().filename().string();
    info.source = o.path;
    info.extra["layout"] = "extracted";
    info.extra["body_frame"] = "the LiDAR's (extrinsics not read: identity)";
    if (!p.gt.empty()) info.extra["groundtruth"] = p.gt_file;
    if (o.sync_hz > 0) info.extra["sync_hz"] = std::to_string(o.sync_hz);
    return info;
}

} // namespace

ConvertReport convert_extracted(const RosbagOptions& o, ConvertContext& out) {
    ConvertReport report;
    const ExtractedPlan p = plan(o, report);
    begin_stream(out.writer, stream_info(o, p), out.provenance);

    const StampedFiles &scans = p.scans, &images = p.images;
    if (!scans.files.empty())
        out.writer.write(lidar_sensor({.id = kTimedLidar,
                                       .name = fs::path(scans.dir).filename().string(),
                                       .rate_hz = p.frames.rate_hz,
                                       .beams = beams_of(read_pcd(scans.files[0], scans.stamps[0]))}));
    ImageShape shape;
    if (!images.files.empty()) {
        shape = probe_image_any(images.files[0]);
        out.writer.write(camera_sensor({.id = kTimedCamera,
                                        .name = fs::path(images.dir).filename().string(),
                                        .shape = shape,
                                        .rate_hz = o.sync_hz > 0 ? o.sync_hz : rate_of(images.stamps)}));
        report.warnings.push_back(o.path + ": camera intrinsics are not read; left unknown (0)");
    }
    if (!p.gt.empty())
        out.writer.write(ground_truth_sensor(
            {.id = kTimedGt, .rate_hz = o.sync_hz > 0 ? o.sync_hz : rate_of(p.gt.stamps_ns)}));

    const std::vector<const StampedFiles*> data = data_sensors(p);
    const auto write_data = [&](std::size_t i, std::uint64_t f, std::size_t n) {
        const StampedFiles& d = *data[i];
        if (&d == &images)
            return write_image_file(out, stream::RecordType::Image, {kTimedCamera, f, d.stamps[n]},
                                    d.files[n], shape);
        const std::vector<stream::Point> points = read_pcd(d.files[n], d.stamps[n]);
        out.writer.write(stream::RecordMeta{kTimedLidar, f, d.stamps[n]}, stream::PointCloud{points});
    };
    const std::vector<stream::ImuSample> no_imu;
    write_timed_frames(out, p.frames, {write_data, no_imu, p.gt, o.sync_hz > 0}, report);
    return report;
}

} // namespace slamfuse::datasets
