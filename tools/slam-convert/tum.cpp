// slam-convert tum: a TUM RGB-D folder.
#include "datasets/readers/tum/tum.hpp"
#include "subcommands.hpp"

#include <memory>

namespace slamfuse::convert_tool {

Subcommand add_tum(CLI::App& app, const Invocation& invocation) {
    const auto o = std::make_shared<datasets::TumOptions>();
    auto* cmd = app.add_subcommand("tum", "TUM RGB-D folder (rgb.txt, depth.txt, groundtruth.txt)");
    cmd->add_option("path", o->path, "rgbd_dataset_freiburgN_NAME/")->required();
    cmd->add_option("--camera", o->camera_file,
                    "camera file 'fx fy cx cy [d0..d4]' (default: from the folder name)");
    cmd->add_option("--max-difference", o->max_difference_s, "largest rgb-depth time difference to pair, s")
        ->capture_default_str();
    cmd->add_option("--offset", o->offset_s, "time offset added to depth stamps, s")->capture_default_str();
    cmd->add_option("--depth-scale", o->depth_scale, "raw depth units per metre")->capture_default_str();
    return conversion(cmd, o, invocation, datasets::convert_tum);
}

} // namespace slamfuse::convert_tool
