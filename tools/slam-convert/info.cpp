// slam-convert info: what a stream holds, and whether it is complete.
#include "stream/reader.hpp"
#include "stream/summary.hpp"
#include "subcommands.hpp"

#include <cstdio>
#include <memory>

namespace slamfuse::convert_tool {
namespace {

struct InfoOptions {
    cli::StreamOptions io;
    bool json = false, verify = false;
};

int info(const InfoOptions& o) {
    stream::ReaderOptions options;
    options.verify_payload_crc = o.verify;
    stream::Reader reader(cli::open_input(o.io.input, o.io.force), options);
    const stream::StreamSummary summary = stream::summarize(reader);
    if (summary.good_bytes == 0) throw Failure(summary.error, kCorrupt); // not a stream at all
    std::fputs((o.json ? stream::to_json(summary) : stream::to_text(summary)).c_str(), stdout);
    std::fflush(stdout);
    if (!summary.complete) throw Failure(summary.error, kCorrupt);
    return kOk;
}

} // namespace

Subcommand add_info(CLI::App& app) {
    const auto o = std::make_shared<InfoOptions>();
    auto* cmd = app.add_subcommand(
        "info", "print a stream's info, sensors, record counts, time span, and whether it is complete");
    cli::add_input(*cmd, o->io);
    cmd->add_flag("--json", o->json, "print one JSON document (schema slamfuse.info/1)");
    cmd->add_flag("--verify", o->verify, "also check every payload CRC");
    return {cmd, [o] { return info(*o); }};
}

} // namespace slamfuse::convert_tool
