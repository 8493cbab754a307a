#include "subcommands.hpp"

#include "datasets/common/errors.hpp"
#include "stream/writer.hpp"

namespace slamfuse::convert_tool {

int convert(const cli::StreamOptions& io, const Invocation& invocation, const Reader& reader) {
    stream::Writer writer(cli::open_output(io.output, io.force));
    datasets::ConvertContext context{writer, cli::provenance(invocation.argc, invocation.argv)};
    datasets::ConvertReport report;
    try {
        report = reader(context); // a DatasetError exits 1, with no end record
    } catch (const datasets::OptionError& e) {
        throw cli::UsageError(e.what());
    }
    writer.finish();
    for (const std::string& w : report.warnings)
        cli::warn(w);
    return cli::kOk;
}

} // namespace slamfuse::convert_tool
