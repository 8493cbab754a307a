// slam-adapter: serves a built-in algorithm over the adapter protocol on stdin/stdout, for
// `slam-run --exec` and for containers. An adapter for another algorithm is this file with that algorithm
// registered (docs/adapter-protocol.md).
#include "algorithm/registry.hpp"
#include "cli/options.hpp"
#include "run/adapter.hpp"

#include <cstdio>
#include <unistd.h>

using namespace slamfuse;

int main(int argc, char** argv) {
    return cli::run("slam-adapter", [&]() -> int {
        auto app_ptr =
            cli::make_app("Serve a SLAM algorithm to slam-run over the adapter protocol (stdin/stdout).");
        CLI::App& app = *app_ptr;
        std::string algorithm;
        bool list = false, idle = false, force = false;
        app.add_option("ALGO", algorithm, "the algorithm to serve (default: the one slam-run asks for)");
        app.add_flag("--list", list, "print every algorithm this adapter serves");
        std::string list_format = "text";
        app.add_option("--list-format", list_format, "text, json or markdown (with --list)")
            ->check(CLI::IsMember({"text", "json", "markdown"}));
        app.add_flag("--idle", idle, "do nothing until killed (a container's main process, for docker exec)");
        app.add_flag("--force", force, "read or write a terminal anyway");
        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        if (list) {
            std::fputs(algorithm::describe_list(algorithm::algorithms(), list_format).c_str(), stdout);
            return kOk;
        }
        if (idle)
            for (;;)
                pause();
        if (!algorithm.empty()) algorithm::require_algorithm(algorithm);
        return run::serve(cli::open_input("-", force), cli::open_output("-", force), algorithm);
    });
}
