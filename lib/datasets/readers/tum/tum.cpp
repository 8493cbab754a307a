#include "datasets/readers/tum/tum.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/text.hpp"
#include "datasets/common/timed_files.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

namespace fs = std::filesystem;

namespace slamfuse::datasets {

std::optional<TumCamera> tum_camera_from_name(const std::string& folder) {
    const std::string name = fs::path(folder).lexically_normal().filename().empty()
                                 ? fs::path(folder).lexically_normal().parent_path().filename().string()
                                 : fs::path(folder).lexically_normal().filename().string();
    if (name.find("freiburg1") != std::string::npos)
        return TumCamera{{517.3, 516.5, 318.6, 255.3}, {0.2624, -0.9531, -0.0054, 0.0026, 1.1633}, "fr1"};
    if (name.find("freiburg2") != std::string::npos)
        return TumCamera{{520.9, 521.0, 325.1, 249.7}, {0.2312, -0.7849, -0.0033, -0.0001, 0.9172}, "fr2"};
    if (name.find("freiburg3") != std::string::npos)
        return TumCamera{{535.4, 539.2, 320.1, 247.6}, {}, "fr3"};
    return std::nullopt;
}

TumCamera read_tum_camera(const std::string& path) {
    require_file(path, "camera file");
    const auto lines = read_lines(path);
    if (lines.size() != 1) throw DatasetError(path + ": expected one line 'fx fy cx cy [d0 d1 d2 d3 d4]'");
    const auto v = parse_numbers(lines[0], path);
    if (v.size() != 4 && v.size() != 9)
        throw DatasetError(path + ": " + std::to_string(v.size()) +
                           " numbers, expected 4 or 9 (fx fy cx cy [d0..d4])");
    TumCamera c{{v[0], v[1], v[2], v[3]}, {v.begin() + 4, v.end()}, path};
    return c;
}

ConvertReport convert_tum(const TumOptions& o, ConvertContext& out) {
    ConvertReport report;
    require_dir(o.path, "TUM RGB-D");
    const FileList rgb = read_file_list(join(o.path, "rgb.txt"), o.path, false);
    const FileList depth = read_file_list(join(o.path, "depth.txt"), o.path, false);
    if (rgb.stamps.empty()) throw DatasetError(join(o.path, "rgb.txt") + ": no images listed");
    const auto pairs = associate(rgb.stamps, depth.stamps, std::llround(o.max_difference_s * 1e9),
                                 std::llround(o.offset_s * 1e9));
    if (pairs.empty())
        throw DatasetError(join(o.path, "depth.txt") + ": no depth image within " +
                           std::to_string(o.max_difference_s) + " s of any image of rgb.txt");
    if (pairs.size() < rgb.stamps.size())
        report.warnings.push_back(
            std::to_string(rgb.stamps.size() - pairs.size()) +
            " RGB images have no depth image within the maximum difference and are skipped");

    TumCamera camera;
    if (!o.camera_file.empty())
        camera = read_tum_camera(o.camera_file);
    else if (auto c = tum_camera_from_name(o.path))
        camera = *c;
    else
        throw DatasetError(
            o.path + ": cannot tell fr1/fr2/fr3 from the folder name (no 'freiburgN'); give --camera FILE");

    geometry::Trajectory gt;
    if (const std::string p = join(o.path, "groundtruth.txt"); is_file(p))
        gt = read_ground_truth(p);
    else
        report.warnings.push_back(p + ": missing; no ground truth");

    std::vector<stream::ImuSample> accel;
    if (const std::string p = join(o.path, "accelerometer.txt"); is_file(p)) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        for (const Line& l : read_lines(p)) {
            const auto f = split_fields(l.text);
            if (f.size() != 4) throw DatasetError(at(p, l.number) + ": expected 'timestamp ax ay az'");
            const auto v = parse_numbers(l, p);
            stream::ImuSample s{};
            try {
                s.stamp_ns = parse_seconds_ns(f[0]);
            } catch (const std::invalid_argument& e) {
                throw DatasetError(at(p, l.number) + ": " + e.what());
            }
            s.gyro = {nan, nan, nan};
            s.accel = {v[1], v[2], v[3]};
            accel.push_back(s);
        }
    }

    std::vector<std::int64_t> frame_stamps;
    for (const auto& [i, j] : pairs)
        frame_stamps.push_back(rgb.stamps[i]);

    const ImageShape rgb_shape = probe_image(rgb.files[pairs[0].first], stream::PixelFormat::Rgb8);
    const ImageShape depth_shape = probe_image(depth.files[pairs[0].second], stream::PixelFormat::Depth16);

    stream::StreamInfo info;
    info.dataset = "tum";
    info.sequence = fs::path(o.path).lexically_normal().filename().string();
    if (info.sequence.empty())
        info.sequence = fs::path(o.path).lexically_normal().parent_path().filename().string();
    info.source = o.path;
    info.extra["association"] = "associate.py, max difference " + std::to_string(o.max_difference_s) + " s";
    info.extra["rgb_images"] = std::to_string(rgb.stamps.size());
    info.extra["depth_images"] = std::to_string(depth.stamps.size());
    begin_stream(out.writer, info, out.provenance);

    enum : std::uint16_t { kRgb = 0, kDepth = 1, kGt = 2, kAccel = 3 };
    stream::SensorInfo cam;
    cam.id = kRgb;
    cam.kind = stream::SensorKind::Camera;
    cam.name = "rgb";
    cam.rate_hz = 30;
    cam.width = rgb_shape.width;
    cam.height = rgb_shape.height;
    cam.format = stream::PixelFormat::Rgb8;
    cam.camera_model = "pinhole";
    cam.intrinsics = camera.intrinsics;
    cam.distortion_model = camera.distortion.empty() ? "none" : "radtan";
    cam.distortion = camera.distortion;
    cam.extra["calibration"] = camera.name;
    out.writer.write(cam);
    stream::SensorInfo dep = cam;
    dep.id = kDepth;
    dep.kind = stream::SensorKind::Depth;
    dep.name = "depth";
    dep.width = depth_shape.width;
    dep.height = depth_shape.height;
    dep.format = stream::PixelFormat::Depth16;
    dep.depth_scale = o.depth_scale;
    dep.members = {kRgb};
    dep.extra["registered_to"] = "rgb";
    out.writer.write(dep);
    if (!gt.empty()) {
        stream::SensorInfo g;
        g.id = kGt;
        g.kind = stream::SensorKind::GroundTruth;
        g.name = "groundtruth";
        g.rate_hz = 100;
        g.reference = "body";
        g.extra["source"] = "groundtruth.txt (motion capture, pose of the colour camera's optical centre)";
        out.writer.write(g);
    }
    if (!accel.empty()) {
        stream::SensorInfo a;
        a.id = kAccel;
        a.kind = stream::SensorKind::Imu;
        a.name = "accelerometer";
        a.extra["gyro"] = "none (NaN)";
        a.extra["units"] = "accelerometer.txt as recorded (Kinect accelerometer, m/s^2)";
        out.writer.write(a);
    }

    const auto gt_bounds = batch_bounds(gt.stamps_ns, frame_stamps);
    std::vector<std::int64_t> accel_stamps;
    for (const auto& s : accel)
        accel_stamps.push_back(s.stamp_ns);
    const auto accel_bounds = batch_bounds(accel_stamps, frame_stamps);
    const std::size_t n = frame_stamps.size();
    for (std::size_t f = 0; f < n; ++f) {
        write_imu(out.writer, kAccel, f, frame_stamps[f], accel, accel_bounds[f], accel_bounds[f + 1]);
        write_poses(out.writer, kGt, f, gt, gt_bounds[f], gt_bounds[f + 1]);
        const auto [i, j] = pairs[f];
        write_image_file(out.writer, stream::RecordType::Image, {kRgb, f, rgb.stamps[i]}, rgb.files[i],
                         rgb_shape);
        write_image_file(out.writer, stream::RecordType::Depth, {kDepth, f, depth.stamps[j]}, depth.files[j],
                         depth_shape, o.depth_scale);
        ++report.frames;
    }
    // Ground truth after the last frame still belongs to the sequence: it goes with the last frame.
    write_poses(out.writer, kGt, n - 1, gt, gt_bounds[n], gt_bounds[n + 1]);
    if (accel_bounds[n + 1] > accel_bounds[n])
        report.warnings.push_back(std::to_string(accel_bounds[n + 1] - accel_bounds[n]) +
                                  " accelerometer samples after the last frame are left out");
    return report;
}

} // namespace slamfuse::datasets
