#include "algorithm/registry.hpp"
#include "errors/report.hpp"
#include "run/adapter.hpp"
#include "slamfuse/version.hpp"

#include <cstdio>
#include <unistd.h>
#include <vector>

namespace slamfuse::run {

namespace {

struct AdapterOptions {
    std::string algorithm, list_format = "text";
    bool help = false, version = false, list = false, idle = false, force = false;
};

AdapterOptions parse(int argc, char** argv) {
    AdapterOptions o;
    const std::vector<std::string> args(argv + 1, argv + argc);
    for (std::size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a == "-h" || a == "--help")
            o.help = true;
        else if (a == "--version")
            o.version = true;
        else if (a == "--list")
            o.list = true;
        else if (a == "--idle")
            o.idle = true;
        else if (a == "--force")
            o.force = true;
        else if (a == "--list-format" && i + 1 < args.size())
            o.list_format = args[++i];
        else if (a.starts_with("-") || !o.algorithm.empty())
            throw UsageError("unexpected argument '" + a + "' (see --help)");
        else
            o.algorithm = a;
    }
    if (o.list_format != "text" && o.list_format != "json" && o.list_format != "markdown")
        throw UsageError("--list-format: expected text, json or markdown, got '" + o.list_format + "'");
    return o;
}

constexpr const char* kUsageText =
    "Serves a SLAM algorithm to slam-run over the adapter protocol on stdin/stdout "
    "(docs/adapter-protocol.md).\n\n"
    "Usage: %s [ALGO] [--list [--list-format text|json|markdown]] [--idle] [--force] [--version]\n\n"
    "  ALGO           the algorithm to serve (default: the one slam-run asks for)\n"
    "  --list         print every algorithm this adapter serves, with its parameters\n"
    "  --idle         do nothing until killed (a container's main process, for docker exec)\n"
    "  --force        read or write a terminal anyway\n";

} // namespace

int adapter_main(std::string_view tool, int argc, char** argv) {
    return report_errors(tool, [&]() -> int {
        const AdapterOptions o = parse(argc, argv);
        const std::string name(tool);
        if (o.help) {
            std::printf(kUsageText, name.c_str());
            return kOk;
        }
        if (o.version) {
            std::printf("%s %s\n", name.c_str(), kVersion);
            return kOk;
        }
        if (o.list) {
            std::fputs(algorithm::describe_list(algorithm::algorithms(), o.list_format).c_str(), stdout);
            return kOk;
        }
        if (o.idle)
            for (;;)
                pause();
        if (!o.algorithm.empty()) algorithm::require_algorithm(o.algorithm);
        if (!o.force && (::isatty(STDIN_FILENO) || ::isatty(STDOUT_FILENO)))
            throw UsageError("refusing to read or write a binary stream on a terminal: slam-run starts "
                             "adapters (slam-run --exec), or give --force");
        return serve(STDIN_FILENO, STDOUT_FILENO, o.algorithm);
    });
}

} // namespace slamfuse::run
