#include "fuzz/catalogue.hpp"

namespace slamfuse::fuzz {

std::string to_string(Family family) {
    switch (family) {
    case Family::Camera:
        return "camera";
    case Family::Depth:
        return "depth";
    case Family::Lidar:
        return "lidar";
    case Family::Imu:
        return "imu";
    case Family::Stream:
        return "stream";
    }
    return "?";
}

const std::vector<KindSpec>& catalogue() {
    constexpr double kBig = 1e9;
    static const std::vector<KindSpec> kinds = {
        // Camera: 8-bit mono or colour images.
        {"brightness",
         Family::Camera,
         {{"delta", std::nullopt, -255, 255, false, "added to every pixel, saturating"}},
         "out = clamp(I + delta) (SLAMFuse)"},
        {"contrast",
         Family::Camera,
         {{"c", std::nullopt, -255, 255, false, "contrast C"}},
         "F = 259 (C + 255) / (255 (259 - C)); out = clamp(F (I - 128) + 128) (SLAMFuse)"},
        {"gamma",
         Family::Camera,
         {{"gamma", std::nullopt, 0.05, 20, false, "exponent"}},
         "out = 255 (I / 255)^gamma"},
        {"blur",
         Family::Camera,
         {{"k", std::nullopt, 1, 99, true, "kernel size"}},
         "box filter cv::blur with a k x k kernel (SLAMFuse's blur)"},
        {"gaussian_blur",
         Family::Camera,
         {{"sigma", std::nullopt, 0, 50, false, "standard deviation in pixels"}},
         "cv::GaussianBlur, kernel 2 ceil(3 sigma) + 1"},
        {"motion_blur",
         Family::Camera,
         {{"length", std::nullopt, 1, 99, true, "streak length in pixels"},
          {"angle_deg", 0.0, -360, 360, false, "streak direction, 0 = along x"}},
         "mean along a line segment of the given length and angle"},
        {"defocus",
         Family::Camera,
         {{"radius", std::nullopt, 0, 50, false, "disc radius in pixels"}},
         "mean over a disc (pillbox) of the given radius"},
        {"noise",
         Family::Camera,
         {{"mean", 0.0, -255, 255, false, "mean"},
          {"stddev", std::nullopt, 0, 255, false, "standard deviation"}},
         "out = clamp(I + N(mean, stddev)) per pixel and channel"},
        {"slamfuse_noise",
         Family::Camera,
         {{"mean", 0.0, -255, 255, false, "mean"},
          {"stddev", std::nullopt, 0, 255, false, "standard deviation"}},
         "n = clamp(round(N(mean, stddev))) in [0, 255], out = clamp(I + n): SLAMFuse's noise (cv::randn "
         "into an 8-bit image, then a saturating add), so it only brightens; OpenCV's generator, seeded"},
        {"salt_pepper",
         Family::Camera,
         {{"fraction", std::nullopt, 0, 1, false, "fraction of pixels replaced"},
          {"salt", 0.5, 0, 1, false, "share of replaced pixels set to 255 (the rest to 0)"}},
         "impulse noise"},
        {"jpeg",
         Family::Camera,
         {{"quality", std::nullopt, 1, 100, true, "JPEG quality"}},
         "encode as JPEG and decode (compression artefacts)"},
        {"occlusion",
         Family::Camera,
         {{"count", 1.0, 1, 100, true, "patches per frame"},
          {"size", 0.2, 0.01, 1, false, "patch side as a fraction of the image's shorter side"},
          {"value", 0.0, 0, 255, false, "patch intensity"}},
         "opaque square patches at random places"},
        {"vignetting",
         Family::Camera,
         {{"strength", std::nullopt, 0, 1, false, "darkening at the corners"}},
         "out = I (1 - strength (r / r_corner)^2)"},
        {"overexposure",
         Family::Camera,
         {{"gain", std::nullopt, 1, 50, false, "exposure gain"}},
         "out = clamp(gain I)"},
        {"downscale",
         Family::Camera,
         {{"factor", std::nullopt, 1, 32, false, "down-scaling factor"}},
         "shrink by factor (area), enlarge back (bilinear): detail lost, size kept"},
        // Depth images (metres inside; 16-bit raw values rounded back).
        {"depth_noise",
         Family::Depth,
         {{"sigma0", 0.0012, 0, 1, false, "noise at zero range, m"},
          {"sigma2", 0.0019, 0, 1, false, "growth with range squared, 1/m"}},
         "z' = z + N(0, sigma0 + sigma2 z^2) (Kinect-style axial noise)"},
        {"depth_holes",
         Family::Depth,
         {{"fraction", std::nullopt, 0, 1, false, "fraction of valid pixels removed"}},
         "random pixels become invalid (0)"},
        {"depth_edge_holes",
         Family::Depth,
         {{"jump_m", 0.1, 0.001, 100, false, "depth jump that makes an edge"},
          {"width", 1.0, 1, 20, true, "pixels removed either side"}},
         "pixels at depth discontinuities become invalid"},
        {"depth_quantise",
         Family::Depth,
         {{"step_m", std::nullopt, 0.0001, 10, false, "quantisation step, m"}},
         "z' = step round(z / step)"},
        {"depth_range",
         Family::Depth,
         {{"min_m", 0.0, 0, kBig, false, "nearest valid depth"}, {"max_m", kBig, 0, kBig, false, "farthest"}},
         "depth outside [min_m, max_m] becomes invalid"},
        // LiDAR point clouds.
        {"dropout",
         Family::Lidar,
         {{"probability", std::nullopt, 0, 1, false, "chance each point is lost"}},
         "each point removed independently"},
        {"range_noise",
         Family::Lidar,
         {{"stddev_m", std::nullopt, 0, 100, false, "range noise, m"}},
         "each point moved along its ray by N(0, stddev)"},
        {"ring_dropout",
         Family::Lidar,
         {{"probability", std::nullopt, 0, 1, false, "chance each ring is lost"}},
         "whole rings (beams) removed"},
        {"range_limit",
         Family::Lidar,
         {{"min_m", 0.0, 0, kBig, false, "nearest kept range"}, {"max_m", kBig, 0, kBig, false, "farthest"}},
         "points outside [min_m, max_m] removed"},
        {"intensity_noise",
         Family::Lidar,
         {{"stddev", std::nullopt, 0, kBig, false, "intensity noise"}},
         "intensity + N(0, stddev), kept >= 0"},
        {"fog",
         Family::Lidar,
         {{"visibility_m", std::nullopt, 1, 1e5, false, "meteorological visibility"},
          {"false_return", 0.3, 0, 1, false, "chance a lost return becomes a false near return"},
          {"near_max_m", 5.0, 0.1, 100, false, "false returns lie within this range"}},
         "alpha = 3.912 / visibility; a return survives with p = exp(-2 alpha r), its intensity times p; "
         "a lost one may come back as a false return at U(0.5 m, min(r, near_max)) on the same ray"},
        // IMU batches.
        {"imu_bias",
         Family::Imu,
         {{"gyro_x", 0.0, -100, 100, false, "rad/s"},
          {"gyro_y", 0.0, -100, 100, false, "rad/s"},
          {"gyro_z", 0.0, -100, 100, false, "rad/s"},
          {"accel_x", 0.0, -1000, 1000, false, "m/s^2"},
          {"accel_y", 0.0, -1000, 1000, false, "m/s^2"},
          {"accel_z", 0.0, -1000, 1000, false, "m/s^2"}},
         "constant offsets added"},
        {"imu_noise",
         Family::Imu,
         {{"gyro_stddev", 0.0, 0, 100, false, "rad/s per sample"},
          {"accel_stddev", 0.0, 0, 1000, false, "m/s^2"}},
         "white noise added per sample and axis"},
        {"imu_scale",
         Family::Imu,
         {{"gyro", 1.0, -10, 10, false, "gyro scale factor"},
          {"accel", 1.0, -10, 10, false, "accel scale factor"}},
         "measurements multiplied"},
        {"imu_spikes",
         Family::Imu,
         {{"probability", std::nullopt, 0, 1, false, "chance per sample"},
          {"gyro", 10.0, 0, 1000, false, "spike size, rad/s"},
          {"accel", 50.0, 0, 10000, false, "spike size, m/s^2"}},
         "a spike of +-size on one random axis of gyro and accel"},
        {"imu_dropout",
         Family::Imu,
         {{"probability", std::nullopt, 0, 1, false, "chance each sample is lost"}},
         "samples removed"},
        // The stream itself.
        {"drop", Family::Stream, {}, "the record is not passed on"},
        {"duplicate",
         Family::Stream,
         {},
         "the record carries the sensor's previous data again (a frozen sensor)"},
        {"timestamp_jitter",
         Family::Stream,
         {{"stddev_s", std::nullopt, 0, 10, false, "jitter, s"}},
         "stamp + N(0, stddev)"},
        {"timestamp_offset",
         Family::Stream,
         {{"offset_s", std::nullopt, -1e6, 1e6, false, "offset, s"}},
         "stamp + offset"},
        {"delay",
         Family::Stream,
         {{"frames", std::nullopt, 1, 1000, true, "lag in frames"}},
         "the sensor's data arrives `frames` frames late: frame f carries the data of frame f - frames"},
    };
    return kinds;
}

const KindSpec* find_kind(const std::string& name) {
    for (const auto& k : catalogue())
        if (k.name == name) return &k;
    return nullptr;
}

} // namespace slamfuse::fuzz
