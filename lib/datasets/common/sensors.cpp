#include "datasets/common/sensors.hpp"

#include <algorithm>

namespace slamfuse::datasets {
namespace {

/// What every sensor description starts with.
stream::SensorInfo sensor(std::uint16_t id, stream::SensorKind kind, const std::string& name, double rate_hz,
                          const stream::Pose& T_body_sensor = {}) {
    stream::SensorInfo s;
    s.id = id;
    s.kind = kind;
    s.name = name;
    s.rate_hz = rate_hz;
    s.T_body_sensor = T_body_sensor;
    return s;
}

} // namespace

stream::SensorInfo camera_sensor(const CameraDescription& c) {
    const bool depth =
        c.shape.format == stream::PixelFormat::Depth16 || c.shape.format == stream::PixelFormat::Depth32F;
    stream::SensorInfo s = sensor(c.id, depth ? stream::SensorKind::Depth : stream::SensorKind::Camera,
                                  c.name, c.rate_hz, c.T_body_sensor);
    s.width = c.shape.width;
    s.height = c.shape.height;
    s.format = c.shape.format;
    s.camera_model = c.model;
    s.intrinsics = c.intrinsics;
    s.distortion_model = c.distortion_model;
    s.distortion = c.distortion;
    s.depth_scale = c.depth_scale;
    return s;
}

stream::SensorInfo registered_depth_sensor(const stream::SensorInfo& camera, std::uint16_t id,
                                           const std::string& name, const ImageShape& shape,
                                           double depth_scale) {
    stream::SensorInfo s = camera;
    s.id = id;
    s.kind = stream::SensorKind::Depth;
    s.name = name;
    s.width = shape.width;
    s.height = shape.height;
    s.format = shape.format;
    s.depth_scale = depth_scale;
    s.members = {camera.id};
    return s;
}

stream::SensorInfo stereo_pair_sensor(const StereoPairDescription& p) {
    stream::SensorInfo s = sensor(p.id, stream::SensorKind::StereoPair, p.name, p.rate_hz);
    s.members = {p.left, p.right};
    if (p.baseline_m) s.extra["baseline_m"] = std::to_string(*p.baseline_m);
    return s;
}

stream::SensorInfo lidar_sensor(const LidarDescription& l) {
    stream::SensorInfo s = sensor(l.id, stream::SensorKind::Lidar, l.name, l.rate_hz, l.T_body_sensor);
    s.beams = l.beams;
    s.fov_up_deg = l.fov_up_deg;
    s.fov_down_deg = l.fov_down_deg;
    s.min_range = l.min_range;
    s.max_range = l.max_range;
    return s;
}

std::uint32_t beams_of(const std::vector<stream::Point>& scan) {
    std::uint32_t beams = 0;
    for (const auto& p : scan)
        beams = std::max<std::uint32_t>(beams, p.ring + 1u);
    return beams;
}

stream::SensorInfo imu_sensor(const ImuDescription& i) {
    stream::SensorInfo s = sensor(i.id, stream::SensorKind::Imu, i.name, i.rate_hz, i.T_body_sensor);
    s.gyro_noise = i.noise.gyro_noise;
    s.gyro_random_walk = i.noise.gyro_random_walk;
    s.accel_noise = i.noise.accel_noise;
    s.accel_random_walk = i.noise.accel_random_walk;
    return s;
}

stream::SensorInfo ground_truth_sensor(const GroundTruthDescription& g) {
    stream::SensorInfo s = sensor(g.id, stream::SensorKind::GroundTruth, g.name, g.rate_hz);
    s.reference = "body";
    if (!g.source.empty()) s.extra["source"] = g.source;
    return s;
}

} // namespace slamfuse::datasets
