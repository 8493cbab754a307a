// slam-convert: datasets into a slamfuse stream; `info` looks inside a stream.
#include "cli/options.hpp"
#include "stream/reader.hpp"
#include "stream/summary.hpp"

#include <cstdio>

using namespace slamfuse;

namespace {

int info(const cli::StreamOptions& io, bool json, bool verify) {
    stream::ReaderOptions options;
    options.verify_payload_crc = verify;
    stream::Reader reader(cli::open_input(io.input, io.force), options);
    const stream::StreamSummary summary = stream::summarize(reader);
    if (summary.good_bytes == 0) throw cli::Failure(summary.error, cli::kCorrupt); // not a stream at all
    std::fputs((json ? stream::to_json(summary) : stream::to_text(summary)).c_str(), stdout);
    std::fflush(stdout);
    if (!summary.complete) throw cli::Failure(summary.error, cli::kCorrupt);
    return cli::kOk;
}

} // namespace

int main(int argc, char** argv) {
    return cli::run("slam-convert", [&]() -> int {
        auto app_ptr = cli::make_app("Convert SLAM datasets into one slamfuse stream, and look inside streams.");
        CLI::App& app = *app_ptr;
        app.require_subcommand(1);

        cli::StreamOptions io;
        bool json = false, verify = false;
        auto* info_cmd = app.add_subcommand(
            "info", "print a stream's info, sensors, record counts, time span, and whether it is complete");
        cli::add_input(*info_cmd, io);
        info_cmd->add_flag("--json", json, "print one JSON document (schema slamfuse.info/1)");
        info_cmd->add_flag("--verify", verify, "also check every payload CRC");

        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        if (*info_cmd) return info(io, json, verify);
        return cli::kOk;
    });
}
