// slam-convert synthetic: a known trajectory through a procedural scene.
#include "datasets/synthetic/generator.hpp"
#include "subcommands.hpp"

#include <memory>
#include <string>

namespace slamfuse::convert_tool {
namespace {

struct SyntheticOptions {
    datasets::synthetic::GeneratorConfig config;
    std::string sensors = "lidar,rgbd,imu", trajectory = "loop";
};

/// The sensors and trajectory named by the options into the config; the camera's intrinsics follow from
/// the image size.
void complete_config(SyntheticOptions& o) {
    try {
        datasets::synthetic::set_sensors(o.config, o.sensors);
        o.config.trajectory.shape = datasets::synthetic::shape_from_string(o.trajectory);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    datasets::synthetic::use_default_view(o.config.camera);
}

} // namespace

Subcommand add_synthetic(CLI::App& app, const Invocation& invocation) {
    const auto o = std::make_shared<SyntheticOptions>();
    auto& c = o->config;
    auto* cmd = app.add_subcommand("synthetic",
                                   "a known trajectory through a procedural scene, with exact ground truth");
    cmd->add_option("--sensors", o->sensors, "any of lidar,rgbd,stereo,imu")->capture_default_str();
    cmd->add_option("--frames", c.frames, "frames to generate")->capture_default_str();
    cmd->add_option("--seed", c.seed, "the same seed gives the same bytes")->capture_default_str();
    cmd->add_option("--trajectory", o->trajectory, "loop, figure-eight or corridor")->capture_default_str();
    cmd->add_option("--speed", c.trajectory.speed, "m/s")->capture_default_str();
    cmd->add_option("--size", c.trajectory.size,
                    "loop radius / figure-eight half width / corridor sway period, m")
        ->capture_default_str();
    cmd->add_option("--rate", c.rate_hz, "frames per second")->capture_default_str();
    cmd->add_option("--beams", c.lidar_config.beams, "LiDAR beams (16, 32, 64)")->capture_default_str();
    cmd->add_option("--columns", c.lidar_config.columns, "LiDAR azimuth steps a revolution")
        ->capture_default_str();
    cmd->add_option("--fov-up", c.lidar_config.fov_up_deg, "deg")->capture_default_str();
    cmd->add_option("--fov-down", c.lidar_config.fov_down_deg, "deg")->capture_default_str();
    cmd->add_option("--lidar-period", c.lidar_config.period,
                    "s a LiDAR revolution (0: every column at the stamp, no motion distortion)")
        ->capture_default_str();
    cmd->add_option("--range-noise", c.lidar_config.range_noise, "LiDAR range noise sigma, m")
        ->capture_default_str();
    cmd->add_option("--width", c.camera.width, "camera image width")->capture_default_str();
    cmd->add_option("--height", c.camera.height, "camera image height")->capture_default_str();
    cmd->add_option("--camera-yaw", c.camera_yaw_deg,
                    "deg the cameras are turned left about the body's z axis (90: looking left)")
        ->check(CLI::Range(-180.0, 180.0))
        ->capture_default_str();
    cmd->parse_complete_callback([o] { complete_config(*o); }); // before any output is opened
    return conversion(
        cmd, o, invocation,
        [](const SyntheticOptions& options, datasets::ConvertContext& ctx) {
            return datasets::synthetic::generate(options.config, ctx);
        },
        false); // rendered pixels, no image files
}

} // namespace slamfuse::convert_tool
