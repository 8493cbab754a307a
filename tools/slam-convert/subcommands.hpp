#pragma once
// The subcommands of slam-convert, one file each: each adds its options to the app and says what runs
// when it was chosen.
#include "cli/options.hpp"
#include "datasets/common/convert.hpp"

#include <functional>
#include <memory>
#include <vector>

namespace slamfuse::convert_tool {

/// The command line, for the provenance record.
struct Invocation {
    int argc;
    char** argv;
};

struct Subcommand {
    CLI::App* app;
    std::function<int()> run; // after parsing, when `app` was chosen
};

Subcommand add_info(CLI::App& app);
Subcommand add_kitti(CLI::App& app, const Invocation& invocation);
Subcommand add_tum(CLI::App& app, const Invocation& invocation);
Subcommand add_euroc(CLI::App& app, const Invocation& invocation);
Subcommand add_uzh_fpv(CLI::App& app, const Invocation& invocation);
/// rosbag, newer-college, darpa-subt.
std::vector<Subcommand> add_bags(CLI::App& app, const Invocation& invocation);
Subcommand add_synthetic(CLI::App& app, const Invocation& invocation);
Subcommand add_export(CLI::App& app);

using Reader = std::function<datasets::ConvertReport(datasets::ConvertContext&)>;
/// Runs one reader into the output and prints its warnings; the end record goes out only when the reader
/// succeeded. `keep_encoded`: PNG/JPEG image files go in as they are (ConvertContext::keep_encoded).
int convert(const cli::StreamOptions& io, const Invocation& invocation, const Reader& reader,
            bool keep_encoded = false);

/// A conversion subcommand: `cmd` with its options bound to `options`, then -o (and --keep-encoded when
/// the reader reads image files); it runs `reader(*options, context)` through convert().
template <class Options, class ReaderFunction>
Subcommand conversion(CLI::App* cmd, std::shared_ptr<Options> options, const Invocation& invocation,
                      ReaderFunction reader, bool image_files = true) {
    const auto io = std::make_shared<cli::StreamOptions>();
    const auto keep_encoded = std::make_shared<bool>(false);
    cli::add_output(*cmd, *io);
    cli::add_quiet(*cmd, *io);
    if (image_files)
        cmd->add_flag("--keep-encoded", *keep_encoded,
                      "store PNG/JPEG image files as they are (decoded when a stage needs pixels; a stream "
                      "1.1 feature) instead of as raw pixels");
    return {cmd, [=] {
                return convert(
                    *io, invocation, [&](datasets::ConvertContext& c) { return reader(*options, c); },
                    *keep_encoded);
            }};
}

} // namespace slamfuse::convert_tool
