// slam-fuzz: perturb sensor data at run time from a JSON config, reproducibly (docs/fuzz-config.md).
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "fuzz/catalogue.hpp"
#include "fuzz/config.hpp"
#include "fuzz/fuzzer.hpp"
#include "fuzz/images.hpp"
#include "fuzz/schema.hpp"
#include "stream/error.hpp"
#include "stream/reader.hpp"
#include "stream/stage.hpp"
#include "stream/writer.hpp"

#include <cstdio>
#include <unistd.h>

using namespace slamfuse;

namespace {

void list_perturbations() {
    for (const auto& k : fuzz::catalogue()) {
        std::printf("%-18s %-7s %s\n", k.name.c_str(), fuzz::to_string(k.family).c_str(), k.help.c_str());
        for (const auto& p : k.params) {
            char fallback[48] = " required";
            if (p.fallback) std::snprintf(fallback, sizeof fallback, " default %g", *p.fallback);
            std::printf("%28s%-13s [%g, %g]%s%s  %s\n", "", p.name.c_str(), p.min, p.max,
                        p.integer ? " integer" : "", fallback, p.help.c_str());
        }
    }
}

/// A first pass over a mapped input: the frame index, and the sensors (so that config mistakes show up
/// before any frame goes out). A fault in the input is left for the main pass to report in order.
std::map<std::uint16_t, stream::SensorInfo> probe(int fd, std::optional<fuzz::StreamIndex>& index) {
    stream::Reader reader(fd);
    try {
        index = fuzz::build_index(reader);
    } catch (const stream::StreamError&) {
        index = std::nullopt;
    }
    return reader.sensors();
}

int fuzz_stream(const fuzz::Config& config, const cli::StreamOptions& io, bool explain, int argc,
                char** argv) {
    const int in = cli::open_input(io.input, io.force);
    stream::raise_pipe_size(in);
    cli::Progress progress = cli::stream_progress(in, io.quiet || explain, io.output == "-");
    stream::Reader reader(in);
    std::optional<fuzz::StreamIndex> index;
    std::map<std::uint16_t, stream::SensorInfo> sensors;
    if (explain) {
        index = fuzz::build_index(reader);
        sensors = reader.sensors();
    } else if (reader.mapped()) {
        sensors = probe(in, index);
    }
    fuzz::Fuzzer fuzzer(config, index);
    if (index || explain) fuzzer.bind_all(sensors);
    if (explain) {
        std::fputs(fuzzer.explain(sensors).c_str(), stdout);
        return kOk;
    }

    cli::Output file(io.output, io.force, io.compress);
    stream::Writer writer(file.fd(), {.compression = file.compression()});
    stream::StageOutput out(writer, cli::provenance(argc, argv));
    while (const stream::Record* record = reader.next()) {
        fuzzer.process(*record, reader, out);
        progress.record(*record);
    }
    out.finish();
    file.commit();
    progress.finish();
    for (const auto& name : fuzzer.unmatched_sensor_names(reader.sensors()))
        cli::warn("no sensor named \"" + name + "\" in the stream; its rules did nothing");
    return kOk;
}

} // namespace

int main(int argc, char** argv) {
    return cli::run("slam-fuzz", [&]() -> int {
        auto app_ptr =
            cli::make_app("Perturb sensor data as it flows past, reproducibly, from a JSON config.");
        CLI::App& app = *app_ptr;
        cli::StreamOptions io;
        std::string config_path;
        bool explain = false, list = false, schema = false;
        int threads = 0;
        cli::add_input(app, io);
        cli::add_output(app, io);
        cli::add_quiet(app, io);
        app.add_option("-c,--config", config_path, "the JSON config (docs/fuzz-config.md)");
        app.add_flag("--explain", explain, "list what would be applied to which frames; write no stream");
        app.add_flag("--list", list, "list every perturbation and its parameters");
        app.add_flag("--schema", schema, "print the config's JSON Schema (slamfuse.fuzz/1)");
        app.add_option("-j,--threads", threads,
                       "threads for image work (0 = OpenCV's default); output is the same")
            ->check(CLI::Range(0, 256));
        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        if (schema) {
            std::fputs(fuzz::json_schema().c_str(), stdout);
            return kOk;
        }
        if (list) {
            list_perturbations();
            return kOk;
        }
        if (config_path.empty()) throw UsageError("--config is required (see --help)");
        if (threads > 0) fuzz::set_image_threads(threads);
        try {
            const fuzz::Config config = fuzz::load_config(config_path);
            for (const auto& warning : config.warnings)
                cli::warn("config " + warning);
            return fuzz_stream(config, io, explain, argc, argv);
        } catch (const fuzz::ConfigError& e) {
            throw UsageError(std::string("config ") + e.what());
        }
    });
}
