#include "cli/options.hpp"

#include "slamfuse/version.hpp"

namespace slamfuse::cli {

std::unique_ptr<CLI::App> make_app(const std::string& description) {
    auto app = std::make_unique<CLI::App>(description, std::string(tool_name()));
    app->set_version_flag("--version", std::string(tool_name()) + " " + kVersion);
    return app;
}

void add_input(CLI::App& app, StreamOptions& o) {
    app.add_option("-i,--input", o.input, "read the stream from FILE ('-' = stdin)")->capture_default_str();
    app.add_flag("--force", o.force, "read or write a binary stream on a terminal");
}

void add_output(CLI::App& app, StreamOptions& o) {
    app.add_option("-o,--output", o.output,
                   "write the stream to FILE ('-' = stdout); FILE.gz, FILE.xz, FILE.zst compressed")
        ->capture_default_str();
    app.add_option("--compress", o.compress, "compress the output stream (default: by the name of -o FILE)")
        ->check(CLI::IsMember({"gzip", "xz", "zstd", "none"}));
    if (!app.get_option_no_throw("--force"))
        app.add_flag("--force", o.force, "read or write a binary stream on a terminal");
}

void add_quiet(CLI::App& app, StreamOptions& o) {
    app.add_flag("-q,--quiet", o.quiet, "no progress line on stderr (drawn only when it is a terminal)");
}

bool parse(CLI::App& app, int argc, char** argv, int& exit_code) {
    try {
        app.parse(argc, argv);
        return true;
    } catch (const CLI::Success& e) { // --help, --help-all, --version: CLI11 prints the right page
        exit_code = app.exit(e);
        return false;
    } catch (const CLI::ParseError& e) {
        throw UsageError(std::string(e.what()) + " (see --help)");
    }
}

} // namespace slamfuse::cli
