// slam-convert uzh-fpv: a UZH-FPV sequence in the text layout.
#include "datasets/readers/uzh_fpv.hpp"
#include "subcommands.hpp"

#include <memory>

namespace slamfuse::convert_tool {

Subcommand add_uzh_fpv(CLI::App& app, const Invocation& invocation) {
    const auto o = std::make_shared<datasets::UzhFpvOptions>();
    auto* cmd =
        app.add_subcommand("uzh-fpv", "UZH-FPV text layout (left_images.txt, imu.txt, groundtruth.txt)");
    cmd->add_option("path", o->path, "the sequence folder")->required();
    cmd->add_option("--calibration", o->calibration,
                    "Kalibr camchain-imucam yaml (default: *camchain*.yaml in the folder)");
    cmd->add_option("--groundtruth", o->groundtruth,
                    "ground truth file (default: groundtruth.txt in the folder)");
    return conversion(cmd, o, invocation, datasets::convert_uzh_fpv);
}

} // namespace slamfuse::convert_tool
