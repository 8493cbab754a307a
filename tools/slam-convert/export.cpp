// slam-convert export: a stream's trajectory as a TUM, KITTI or EuRoC file, its images as PNG and its
// LiDAR scans as PCD.
#include "datasets/export/export.hpp"
#include "datasets/common/errors.hpp"
#include "subcommands.hpp"

#include <cstdio>
#include <memory>
#include <string>
#include <tuple>

namespace slamfuse::convert_tool {
namespace {

struct ExportCommand {
    datasets::ExportOptions options;
    std::string format = "tum", frames;
    cli::StreamOptions io;
};

int run_export(ExportCommand c) {
    try {
        c.options.format = geometry::trajectory_format_from_string(c.format);
    } catch (const std::invalid_argument& e) {
        throw UsageError(e.what());
    }
    if (!c.frames.empty())
        std::tie(c.options.first_frame, c.options.last_frame) = datasets::parse_frame_range(c.frames);
    stream::Reader reader(cli::open_input(c.io.input, c.io.force));
    const auto r = datasets::export_stream(reader, c.options);
    if (!c.options.images_dir.empty())
        std::fprintf(stderr, "slam-convert: %zu images written to %s\n", r.images,
                     c.options.images_dir.c_str());
    if (!c.options.clouds_dir.empty())
        std::fprintf(stderr, "slam-convert: %zu clouds written to %s\n", r.clouds,
                     c.options.clouds_dir.c_str());
    return kOk;
}

} // namespace

Subcommand add_export(CLI::App& app) {
    const auto c = std::make_shared<ExportCommand>();
    datasets::ExportOptions& o = c->options;
    auto* cmd =
        app.add_subcommand("export", "write a stream's ground truth or estimates as a TUM, KITTI or EuRoC "
                                     "file, its images as PNG and its LiDAR scans as PCD");
    cli::add_input(*cmd, c->io);
    cmd->add_option("--what", o.what, "gt or est")->capture_default_str();
    cmd->add_option("--format", c->format, "tum, kitti or euroc")->capture_default_str();
    cmd->add_option("-o,--output", o.output, "trajectory file ('-' = stdout, '' = none)")
        ->capture_default_str();
    cmd->add_option("--sensor", o.sensor, "the pose sensor, when the stream has several");
    cmd->add_option("--times", o.times, "KITTI: also write the stamps (s) to this file");
    cmd->add_option("--images", o.images_dir, "write images as PNG to DIR/<sensor>/<frame>.png");
    cmd->add_option("--clouds", o.clouds_dir,
                    "write LiDAR scans as binary PCD to DIR/<sensor>/<frame>-<sec>_<nsec>.pcd");
    cmd->add_option("--frames", c->frames, "frame range A:B (inclusive) of the images and clouds");
    cmd->add_option("--image-sensor", o.image_sensors, "only these camera/depth sensors (repeatable)");
    return {cmd, [c] { return run_export(*c); }};
}

} // namespace slamfuse::convert_tool
