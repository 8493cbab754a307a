// slam-convert: datasets into a slamfuse stream; `info` looks inside a stream; `export` writes trajectories.
// Each subcommand is in its own file (subcommands.hpp); this one only dispatches.
#include "subcommands.hpp"

using namespace slamfuse;

int main(int argc, char** argv) {
    return cli::run("slam-convert", [&]() -> int {
        auto app = cli::make_app("Convert SLAM datasets into one slamfuse stream, and look inside streams.");
        app->require_subcommand(1);
        const convert_tool::Invocation invocation{argc, argv};
        std::vector<convert_tool::Subcommand> subcommands = {
            convert_tool::add_info(*app), convert_tool::add_kitti(*app, invocation),
            convert_tool::add_tum(*app, invocation), convert_tool::add_euroc(*app, invocation),
            convert_tool::add_uzh_fpv(*app, invocation)};
        for (auto& bag : convert_tool::add_bags(*app, invocation))
            subcommands.push_back(std::move(bag));
        subcommands.push_back(convert_tool::add_synthetic(*app, invocation));
        subcommands.push_back(convert_tool::add_export(*app));

        int code = 0;
        if (!cli::parse(*app, argc, argv, code)) return code;
        for (const auto& s : subcommands)
            if (*s.app) return s.run();
        return kOk;
    });
}
