// slam-convert euroc: an EuRoC MAV sequence in the ASL layout.
#include "datasets/readers/euroc.hpp"
#include "subcommands.hpp"

#include <memory>

namespace slamfuse::convert_tool {

Subcommand add_euroc(CLI::App& app, const Invocation& invocation) {
    const auto o = std::make_shared<datasets::EurocOptions>();
    auto* cmd = app.add_subcommand("euroc", "EuRoC MAV ASL folder (mav0/ or its parent)");
    cmd->add_option("path", o->path, "MH_01_easy/ or MH_01_easy/mav0/")->required();
    cmd->add_option("--groundtruth", o->groundtruth, "ground truth as a TUM or EuRoC trajectory file");
    return conversion(cmd, o, invocation, datasets::convert_euroc);
}

} // namespace slamfuse::convert_tool
