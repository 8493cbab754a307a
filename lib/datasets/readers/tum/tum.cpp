#include "datasets/readers/tum/tum.hpp"

#include "datasets/common/frame_timing.hpp"
#include "datasets/common/image_file.hpp"
#include "datasets/common/output.hpp"
#include "datasets/common/sensors.hpp"
#include "datasets/common/timed_files.hpp"

#include <cmath>
#include <limits>

namespace slamfuse::datasets {
namespace {

enum : std::uint16_t { kRgb = 0, kDepth = 1, kGt = 2, kAccel = 3 };

/// What the folder holds: the RGB-D pairs (index pairs into rgb and depth), the camera, the ground truth
/// and accelerometer samples when there are any.
struct TumPlan {
    FileList rgb, depth;
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    std::vector<std::int64_t> frame_stamps; // the RGB stamp of each pair
    TumCamera camera;
    geometry::Trajectory gt;
    std::vector<stream::ImuSample> accel;
};

TumCamera choose_camera(const TumOptions& o) {
    if (!o.camera_file.empty()) return read_tum_camera(o.camera_file);
    if (auto c = tum_camera_from_name(o.path)) return *c;
    throw DatasetError(o.path +
                       ": cannot tell fr1/fr2/fr3 from the folder name (no 'freiburgN'); give --camera FILE");
}

/// accelerometer.txt: `stamp ax ay az`; no gyro (NaN).
std::vector<stream::ImuSample> read_accelerometer(const std::string& path) {
    std::vector<stream::ImuSample> accel;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (const Line& l : read_lines(path)) {
        const auto f = split_fields(l.text);
        if (f.size() != 4) throw DatasetError(at(path, l.number) + ": expected 'timestamp ax ay az'");
        const auto v = parse_numbers(l, path);
        stream::ImuSample s{};
        s.stamp_ns = stamp_at(parse_seconds_ns, f[0], path, l.number);
        s.gyro = {nan, nan, nan};
        s.accel = {v[1], v[2], v[3]};
        accel.push_back(s);
    }
    return accel;
}

TumPlan plan(const TumOptions& o, ConvertReport& report) {
    TumPlan p;
    require_dir(o.path, "TUM RGB-D");
    p.rgb = read_file_list(join(o.path, "rgb.txt"), o.path, kSecondsFileIndex);
    p.depth = read_file_list(join(o.path, "depth.txt"), o.path, kSecondsFileIndex);
    if (p.rgb.stamps.empty()) throw DatasetError(join(o.path, "rgb.txt") + ": no images listed");
    p.pairs = associate(p.rgb.stamps, p.depth.stamps, std::llround(o.max_difference_s * 1e9),
                        std::llround(o.offset_s * 1e9));
    if (p.pairs.empty())
        throw DatasetError(join(o.path, "depth.txt") + ": no depth image within " +
                           std::to_string(o.max_difference_s) + " s of any image of rgb.txt");
    if (p.pairs.size() < p.rgb.stamps.size())
        report.warnings.push_back(
            std::to_string(p.rgb.stamps.size() - p.pairs.size()) +
            " RGB images have no depth image within the maximum difference and are skipped");
    p.camera = choose_camera(o);
    if (const std::string gt = join(o.path, "groundtruth.txt"); is_file(gt))
        p.gt = read_ground_truth(gt);
    else
        report.warnings.push_back(gt + ": missing; no ground truth");
    if (const std::string accel = join(o.path, "accelerometer.txt"); is_file(accel))
        p.accel = read_accelerometer(accel);
    for (const auto& [i, j] : p.pairs)
        p.frame_stamps.push_back(p.rgb.stamps[i]);
    return p;
}

stream::StreamInfo stream_info(const TumOptions& o, const TumPlan& p) {
    stream::StreamInfo info;
    info.dataset = "tum";
    info.sequence = folder_name(o.path);
    info.source = o.path;
    info.extra["association"] = "associate.py, max difference " + std::to_string(o.max_difference_s) + " s";
    info.extra["rgb_images"] = std::to_string(p.rgb.stamps.size());
    info.extra["depth_images"] = std::to_string(p.depth.stamps.size());
    return info;
}

/// The colour camera, the depth camera registered to it, the ground truth and the accelerometer.
void describe_sensors(stream::Writer& writer, const TumOptions& o, const TumPlan& p,
                      const ImageShape& rgb_shape, const ImageShape& depth_shape) {
    stream::SensorInfo rgb =
        camera_sensor({.id = kRgb,
                       .name = "rgb",
                       .shape = rgb_shape,
                       .rate_hz = 30,
                       .intrinsics = p.camera.intrinsics,
                       .distortion_model = p.camera.distortion.empty() ? "none" : "radtan",
                       .distortion = p.camera.distortion});
    rgb.extra["calibration"] = p.camera.name;
    writer.write(rgb);
    stream::SensorInfo depth = registered_depth_sensor(rgb, kDepth, "depth", depth_shape, o.depth_scale);
    depth.extra["registered_to"] = rgb.name;
    writer.write(depth);
    if (!p.gt.empty())
        writer.write(ground_truth_sensor(
            {.id = kGt,
             .rate_hz = 100,
             .source = "groundtruth.txt (motion capture, pose of the colour camera's optical centre)"}));
    if (!p.accel.empty()) {
        stream::SensorInfo a = imu_sensor({.id = kAccel, .name = "accelerometer"});
        a.extra["gyro"] = "none (NaN)";
        a.extra["units"] = "accelerometer.txt as recorded (Kinect accelerometer, m/s^2)";
        writer.write(a);
    }
}

} // namespace

ConvertReport convert_tum(const TumOptions& o, ConvertContext& out) {
    ConvertReport report;
    const TumPlan p = plan(o, report);
    const ImageShape rgb_shape = probe_image(p.rgb.files[p.pairs[0].first], stream::PixelFormat::Rgb8);
    const ImageShape depth_shape =
        probe_image(p.depth.files[p.pairs[0].second], stream::PixelFormat::Depth16);

    begin_stream(out.writer, stream_info(o, p), out.provenance);
    describe_sensors(out.writer, o, p, rgb_shape, depth_shape);

    const auto gt_bounds = batch_bounds(p.gt.stamps_ns, p.frame_stamps);
    std::vector<std::int64_t> accel_stamps;
    for (const auto& s : p.accel)
        accel_stamps.push_back(s.stamp_ns);
    const auto accel_bounds = batch_bounds(accel_stamps, p.frame_stamps);
    const std::size_t n = p.frame_stamps.size();
    for (std::size_t f = 0; f < n; ++f) {
        write_imu(out.writer, kAccel, f, p.frame_stamps[f], p.accel, accel_bounds[f], accel_bounds[f + 1]);
        write_poses(out.writer, kGt, f, p.gt, gt_bounds[f], gt_bounds[f + 1]);
        const auto [i, j] = p.pairs[f];
        write_image_file(out, stream::RecordType::Image, {kRgb, f, p.rgb.stamps[i]}, p.rgb.files[i],
                         rgb_shape);
        write_image_file(out, stream::RecordType::Depth, {kDepth, f, p.depth.stamps[j]}, p.depth.files[j],
                         depth_shape, o.depth_scale);
        frame_written(out, report, n);
    }
    // Ground truth after the last frame still belongs to the sequence: it goes with the last frame.
    write_poses(out.writer, kGt, n - 1, p.gt, gt_bounds[n], gt_bounds[n + 1]);
    warn_after_last_frame(accel_bounds, "accelerometer samples", report);
    return report;
}

} // namespace slamfuse::datasets
