// slam-convert kitti: a raw drive or an odometry sequence.
#include "datasets/readers/kitti/kitti.hpp"
#include "subcommands.hpp"

#include <memory>

namespace slamfuse::convert_tool {

Subcommand add_kitti(CLI::App& app, const Invocation& invocation) {
    const auto o = std::make_shared<datasets::KittiOptions>();
    auto* cmd = app.add_subcommand("kitti", "KITTI raw drive folder or odometry sequence folder");
    cmd->add_option("path", o->path, "DATE/DATE_drive_NNNN_sync/ or dataset/sequences/NN/")->required();
    cmd->add_flag("!--no-lidar", o->lidar, "leave out the Velodyne scans");
    cmd->add_flag("!--no-images", o->images, "leave out the camera images");
    return conversion(cmd, o, invocation, datasets::convert_kitti);
}

} // namespace slamfuse::convert_tool
