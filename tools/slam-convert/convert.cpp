#include "subcommands.hpp"

#include "cli/progress.hpp"
#include "datasets/common/errors.hpp"
#include "stream/writer.hpp"

namespace slamfuse::convert_tool {

int convert(const cli::StreamOptions& io, const Invocation& invocation, const Reader& reader,
            bool keep_encoded) {
    cli::Output file(io.output, io.force, io.compress);
    stream::Writer writer(file.fd(), {.compression = file.compression()});
    cli::Progress progress(cli::progress_wanted(io.quiet, io.output == "-"));
    datasets::ConvertContext context{writer, cli::provenance(invocation.argc, invocation.argv),
                                     [&progress](std::uint64_t written, std::uint64_t total) {
                                         progress.set_total(total);
                                         progress.update(written);
                                     },
                                     keep_encoded};
    const datasets::ConvertReport report =
        reader(context); // a DatasetError exits 1 (a UsageError 2), with no end record
    writer.finish();
    file.commit();
    progress.finish();
    for (const std::string& w : report.warnings)
        cli::warn(w);
    return kOk;
}

} // namespace slamfuse::convert_tool
