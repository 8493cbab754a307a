#include "datasets/synthetic/generator.hpp"

#include "datasets/common/output.hpp"
#include "datasets/common/sensors.hpp"
#include "geometry/se3.hpp"

#include <numbers>
#include <sstream>
#include <stdexcept>

namespace slamfuse::datasets::synthetic {

void set_sensors(GeneratorConfig& c, const std::string& list) {
    c.lidar = c.rgbd = c.stereo = c.imu = false;
    std::stringstream ss(list);
    for (std::string s; std::getline(ss, s, ',');) {
        if (s == "lidar")
            c.lidar = true;
        else if (s == "rgbd")
            c.rgbd = true;
        else if (s == "stereo")
            c.stereo = true;
        else if (s == "imu")
            c.imu = true;
        else
            throw std::invalid_argument("unknown sensor '" + s + "' (lidar, rgbd, stereo, imu)");
    }
}

void use_default_view(CameraConfig& camera) {
    camera.cx = (camera.width - 1) / 2.0;
    camera.cy = (camera.height - 1) / 2.0;
    camera.fx = camera.fy = camera.width / (2 * 0.637); // 0.637 = tan(65 deg / 2), rounded
}

Mounts mounts(const GeneratorConfig& c) {
    Mounts m;
    m.lidar = Eigen::Isometry3d::Identity();
    m.lidar.translation() = Eigen::Vector3d(0, 0, 1.0);
    Eigen::Matrix3d R; // columns: the optical axes x (right), y (down), z (forward) in the body frame
    R << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    const Eigen::Matrix3d yaw =
        Eigen::AngleAxisd(c.camera_yaw_deg * std::numbers::pi / 180, Eigen::Vector3d::UnitZ())
            .toRotationMatrix();
    m.camera = Eigen::Isometry3d::Identity();
    m.camera.linear() = yaw * R;
    m.camera.translation() = Eigen::Vector3d(0.3, 0, 0.5);
    const Eigen::Vector3d half_baseline =
        yaw * Eigen::Vector3d(0, c.stereo_baseline / 2, 0); // left of the camera
    m.left = m.camera;
    m.left.translation() += half_baseline;
    m.right = m.camera;
    m.right.translation() -= half_baseline;
    return m;
}

namespace {
enum : std::uint16_t {
    kLidar = 0,
    kRgb = 1,
    kDepth = 2,
    kLeft = 3,
    kRight = 4,
    kPair = 5,
    kImu = 6,
    kGt = 7
};

stream::SensorInfo camera_info(std::uint16_t id, const std::string& name, const GeneratorConfig& c,
                               const Eigen::Isometry3d& mount, stream::PixelFormat format) {
    const CameraConfig& cam = c.camera;
    return camera_sensor({.id = id,
                          .name = name,
                          .shape = {cam.width, cam.height, format},
                          .rate_hz = c.rate_hz,
                          .T_body_sensor = geometry::to_stream(mount),
                          .intrinsics = {cam.fx, cam.fy, cam.cx, cam.cy},
                          .distortion_model = "none"});
}

/// The LiDAR, RGB-D camera, stereo pair and IMU that the config switches on, and the ground truth.
void describe_sensors(stream::Writer& writer, const GeneratorConfig& c, const Mounts& m) {
    if (c.lidar) {
        const LidarConfig& l = c.lidar_config;
        stream::SensorInfo s = lidar_sensor({.id = kLidar,
                                             .name = "lidar",
                                             .rate_hz = c.rate_hz,
                                             .T_body_sensor = geometry::to_stream(m.lidar),
                                             .beams = l.beams,
                                             .fov_up_deg = l.fov_up_deg,
                                             .fov_down_deg = l.fov_down_deg,
                                             .min_range = l.min_range,
                                             .max_range = l.max_range});
        s.extra["range_noise_m"] = std::to_string(l.range_noise);
        s.extra["point_time"] = "offset from the stamp; each point in the sensor frame of its own time";
        writer.write(s);
    }
    if (c.rgbd) {
        const stream::SensorInfo rgb = camera_info(kRgb, "rgb", c, m.camera, stream::PixelFormat::Rgb8);
        writer.write(rgb);
        writer.write(registered_depth_sensor(rgb, kDepth, "depth",
                                             {c.camera.width, c.camera.height, stream::PixelFormat::Depth16},
                                             c.camera.depth_scale));
    }
    if (c.stereo) {
        writer.write(camera_info(kLeft, "left", c, m.left, stream::PixelFormat::Mono8));
        writer.write(camera_info(kRight, "right", c, m.right, stream::PixelFormat::Mono8));
        writer.write(stereo_pair_sensor({.id = kPair,
                                         .rate_hz = c.rate_hz,
                                         .left = kLeft,
                                         .right = kRight,
                                         .baseline_m = c.stereo_baseline}));
    }
    if (c.imu) {
        const ImuConfig& i = c.imu_config;
        writer.write(
            imu_sensor({.id = kImu,
                        .name = "imu",
                        .rate_hz = i.rate_hz,
                        .noise = {i.gyro_noise, i.gyro_random_walk, i.accel_noise, i.accel_random_walk}}));
    }
    writer.write(ground_truth_sensor(
        {.id = kGt, .rate_hz = c.rate_hz, .source = "exact (the generating trajectory)"}));
}

template <class T>
void write_pixels(stream::Writer& w, stream::RecordType type, const stream::RecordMeta& meta,
                  const std::vector<T>& pixels, std::uint32_t width, std::uint32_t height,
                  stream::PixelFormat format, double depth_scale = 0) {
    const stream::Image img{
        width,  height,      static_cast<std::uint32_t>(width * stream::bytes_per_pixel(format)),
        format, depth_scale, reinterpret_cast<const std::uint8_t*>(pixels.data())};
    w.write(type, meta, stream::encode(img));
}
} // namespace

ConvertReport generate(const GeneratorConfig& c, ConvertContext& out) {
    if (c.frames == 0) throw std::invalid_argument("--frames must be at least 1");
    if (c.rate_hz <= 0 || c.trajectory.speed <= 0)
        throw std::invalid_argument("--rate and --speed must be positive");
    if (c.lidar_config.beams < 1 || c.lidar_config.columns < 1)
        throw std::invalid_argument("LiDAR needs beams and columns");
    if (!(c.lidar_config.period >= 0)) throw std::invalid_argument("--lidar-period must be >= 0");
    ConvertReport report;
    const std::int64_t period_ns = static_cast<std::int64_t>(std::llround(1e9 / c.rate_hz));
    const double duration = static_cast<double>(c.frames) * period_ns * 1e-9;
    const Scene scene = build_scene(c.trajectory, duration + c.lidar_config.period, c.seed);
    const Mounts m = mounts(c);

    stream::StreamInfo info;
    info.dataset = "synthetic";
    info.sequence = to_string(c.trajectory.shape);
    info.source = "slam-convert synthetic";
    info.extra["seed"] = std::to_string(c.seed);
    info.extra["speed_mps"] = std::to_string(c.trajectory.speed);
    info.extra["scene"] = std::to_string(scene.boxes.size()) + " boxes and walls, " +
                          std::to_string(scene.poles.size()) + " poles";
    begin_stream(out.writer, info, out.provenance);

    describe_sensors(out.writer, c, m);

    Random lidar_noise(substream_seed(c.seed, 1));
    ImuModel imu(c.imu_config, substream_seed(c.seed, 2));
    const std::int64_t imu_period_ns = static_cast<std::int64_t>(std::llround(1e9 / c.imu_config.rate_hz));
    std::int64_t next_imu_ns = 0;
    std::vector<stream::ImuSample> batch;
    std::vector<std::uint8_t> rgb, gray_l, gray_r;
    std::vector<std::uint16_t> depth;
    const auto lidar_pose = [&](double t) { return pose_at(c.trajectory, t) * m.lidar; };
    constexpr std::int64_t kStart = 1'000'000'000; // stamps start at 1 s
    for (std::uint64_t f = 0; f < c.frames; ++f) {
        const std::int64_t t_ns = static_cast<std::int64_t>(f) * period_ns;
        const double t = t_ns * 1e-9;
        const std::int64_t stamp = kStart + t_ns;
        if (c.imu) {
            batch.clear();
            for (; next_imu_ns <= t_ns; next_imu_ns += imu_period_ns)
                batch.push_back(imu.sample(c.trajectory, next_imu_ns * 1e-9, kStart + next_imu_ns));
            out.writer.write(stream::RecordMeta{kImu, f, stamp}, stream::ImuBatch{batch});
        }
        const Eigen::Isometry3d body = pose_at(c.trajectory, t);
        write_pose(out.writer, kGt, f, stamp, geometry::to_stream(body));
        if (c.lidar) {
            const auto points = render_lidar(scene, c.lidar_config, lidar_pose, t, lidar_noise);
            out.writer.write(stream::RecordMeta{kLidar, f, stamp}, stream::PointCloud{points});
        }
        if (c.rgbd) {
            render_camera(scene, c.camera, body * m.camera, &rgb, nullptr, &depth);
            write_pixels(out.writer, stream::RecordType::Image, {kRgb, f, stamp}, rgb, c.camera.width,
                         c.camera.height, stream::PixelFormat::Rgb8);
            write_pixels(out.writer, stream::RecordType::Depth, {kDepth, f, stamp}, depth, c.camera.width,
                         c.camera.height, stream::PixelFormat::Depth16, c.camera.depth_scale);
        }
        if (c.stereo) {
            render_camera(scene, c.camera, body * m.left, nullptr, &gray_l, nullptr);
            render_camera(scene, c.camera, body * m.right, nullptr, &gray_r, nullptr);
            write_pixels(out.writer, stream::RecordType::Image, {kLeft, f, stamp}, gray_l, c.camera.width,
                         c.camera.height, stream::PixelFormat::Mono8);
            write_pixels(out.writer, stream::RecordType::Image, {kRight, f, stamp}, gray_r, c.camera.width,
                         c.camera.height, stream::PixelFormat::Mono8);
        }
        frame_written(out, report, c.frames);
    }
    return report;
}

} // namespace slamfuse::datasets::synthetic
