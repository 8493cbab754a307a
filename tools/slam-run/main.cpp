// slam-run: drives one SLAM algorithm over a stream (built in, a local adapter process, or an adapter in a
// container) and appends its estimate, events and per-frame timings.
#include "cli/options.hpp"
#include "cli/progress.hpp"
#include "run/docker.hpp"
#include "run/drive.hpp"
#include "run/param_sources.hpp"
#include "run/process.hpp"
#include "run/remote_runner.hpp"
#include "run/shm_place.hpp"
#include "stream/stage.hpp"

#include <cstdio>
#include <filesystem>
#include <optional>

using namespace slamfuse;

namespace {

struct Options {
    std::string algorithm;
    bool list = false;
    std::string list_format = "text";
    std::vector<std::string> params;
    std::string config;
    std::string exec, container, image;
    std::vector<std::string> mounts;
    std::string transport = "auto", shm_dir;
    double frame_timeout = 0;
    double start_timeout = 60;
    run::DriveConfig drive;
};

std::string join(const std::vector<std::string>& words) {
    std::string s;
    for (const std::string& w : words)
        s += (s.empty() ? "" : " ") + w;
    return s;
}

/// Where a container made by --image sees the shared folder.
constexpr const char* kImageShmDir = "/slamfuse-shm";

/// --transport and --shm-dir; --exec alone uses /dev/shm, --container only a folder it is given.
run::ShmOptions shm_options(const Options& o) {
    run::ShmOptions shm;
    if (o.transport == "pipe") shm.transport = run::Transport::Pipe;
    if (o.transport == "shm") shm.transport = run::Transport::Shm;
    if (!o.shm_dir.empty()) {
        const run::ShmPlace place = run::parse_shm_place(o.shm_dir);
        shm.host_dir = place.host_dir;
        shm.adapter_dir = place.adapter_dir;
        shm.note = cli::note;
    } else if (o.container.empty() && o.image.empty()) {
        shm.host_dir = run::default_shm_dir();
    }
    if (shm.transport == run::Transport::Shm && shm.host_dir.empty() && o.image.empty())
        throw UsageError("--transport shm needs a shared folder: give --shm-dir HOST_DIR[:CONTAINER_DIR]");
    return shm;
}

int run_tool(int argc, char** argv, const Options& o, const cli::StreamOptions& io) {
    if (o.list) {
        std::fputs(algorithm::describe_list(algorithm::algorithms(), o.list_format).c_str(), stdout);
        return kOk;
    }
    const bool external = !o.exec.empty() || !o.container.empty() || !o.image.empty();
    if (o.algorithm.empty() && !external) throw UsageError("name an algorithm (see --list), or give --exec");
    if (!o.container.empty() && !o.image.empty())
        throw UsageError("--container and --image exclude each other");
    if (!o.mounts.empty() && o.image.empty()) throw UsageError("--mount needs --image");
    std::map<std::string, std::string> given =
        o.config.empty() ? std::map<std::string, std::string>{} : run::load_config(o.config);
    for (const auto& [key, value] : run::parse_assignments(o.params))
        given[key] = value;
    run::DriveConfig drive = o.drive;
    drive.params = given;

    run::RunnerFactory make;
    std::optional<run::TempFolder> shm_folder;  // a fresh shared folder for --image
    std::optional<run::RunContainer> container; // removed when this function ends, however it ends
    // An interrupting signal (SIGINT, SIGTERM, SIGHUP) removes them before slam-run ends, also a container
    // being made; after a SIGKILL the container's guard process removes it (lib/run/docker.hpp).
    const cli::InterruptCleanup interrupted([&shm_folder] {
        run::remove_run_containers();
        std::error_code ignored;
        if (shm_folder) std::filesystem::remove_all(shm_folder->path(), ignored);
    });
    if (!external) {
        const algorithm::AlgorithmInfo& info = algorithm::require_algorithm(o.algorithm);
        const algorithm::ParamValues params = algorithm::resolve_params(info.params, given, info.name);
        make = [&info, params](const stream::StreamInfo& source) {
            return run::make_local_runner(info, params, source);
        };
    } else {
        run::RemoteOptions remote;
        try {
            remote.command = run::split_command(o.exec.empty() ? "slam-adapter" : o.exec);
        } catch (const std::invalid_argument& e) {
            throw UsageError(std::string("--exec: ") + e.what());
        }
        if (remote.command.empty()) throw UsageError("--exec: empty command");
        remote.label = "'" + join(remote.command) + "'";
        remote.shm = shm_options(o);
        std::vector<std::string> mounts = o.mounts;
        if (!o.image.empty() && remote.shm.transport != run::Transport::Pipe) {
            if (remote.shm.host_dir.empty()) {
                if (const std::string base = run::default_shm_dir(); !base.empty()) {
                    shm_folder.emplace(base);
                    remote.shm.host_dir = shm_folder->path();
                }
            }
            if (remote.shm.adapter_dir.empty()) remote.shm.adapter_dir = kImageShmDir;
            if (!remote.shm.host_dir.empty())
                mounts.push_back(remote.shm.host_dir + ":" + remote.shm.adapter_dir);
        }
        remote.algorithm = o.algorithm;
        remote.params = given;
        remote.frame_timeout_s = o.frame_timeout;
        remote.start_timeout_s = o.start_timeout;
        try {
            if (!o.container.empty()) {
                run::check_container(o.container);
                remote.command = run::exec_command(o.container, remote.command);
                remote.label += " in container '" + o.container + "'";
                remote.in_container = true;
            } else if (!o.image.empty()) {
                container.emplace(o.image, mounts, shm_folder ? shm_folder->path() : std::string());
                remote.command = run::exec_command(container->name(), remote.command);
                remote.label += " in a container of image '" + o.image + "'";
                remote.in_container = true;
            }
            make = [remote](const stream::StreamInfo& source) {
                run::RemoteOptions options = remote;
                options.source = source;
                return run::make_remote_runner(options);
            };
        } catch (const Failure& e) { // docker or the container cannot be used: the run did not start
            make = [failure = e](const stream::StreamInfo&) -> std::unique_ptr<run::Runner> {
                throw failure;
            };
        }
    }

    const int in = cli::open_input(io.input, io.force);
    cli::Progress progress = cli::stream_progress(in, io.quiet, io.output == "-");
    drive.on_record = [&progress](const stream::Record& r) { progress.record(r); };
    stream::Reader reader(in);
    // The output drains on the writer's thread while the algorithm computes (docs/benchmarks.md).
    cli::Output file(io.output, io.force, io.compress);
    stream::Writer writer(file.fd(), {.background = true, .compression = file.compression()});
    stream::StageOutput output(writer, cli::provenance(argc, argv));
    const run::DriveSummary summary = run::drive(reader, output, make, drive);
    file.commit(); // the stream is complete, also after a failure of the algorithm
    progress.finish();
    if (!summary.start_failure.empty())
        throw Failure(summary.start_failure + "; the output stream is complete", summary.start_code);
    if (summary.failures > 0)
        throw Failure("the algorithm failed " + std::to_string(summary.failures) + " time(s) (" +
                          std::to_string(summary.restarts) + " restart(s)); first: " + summary.first_failure +
                          "; the output stream is complete",
                      kAlgorithmFailed);
    return kOk;
}

} // namespace

int main(int argc, char** argv) {
    return cli::run("slam-run", [&]() -> int {
        auto app_ptr =
            cli::make_app("Run one SLAM algorithm over a stream; append its poses, events and timings.");
        CLI::App& app = *app_ptr;
        Options o;
        cli::StreamOptions io;
        app.add_option("ALGO", o.algorithm,
                       "built-in algorithm (see --list), or the one to ask an adapter for");
        app.add_flag("--list", o.list, "print every built-in algorithm with its sensors and parameters");
        app.add_option("--list-format", o.list_format, "text, json or markdown (with --list)")
            ->check(CLI::IsMember({"text", "json", "markdown"}));
        app.add_option("--param", o.params, "algorithm parameter KEY=VALUE (repeatable; wins over --config)");
        app.add_option("--config", o.config, "JSON object of algorithm parameters");
        app.add_option("--exec", o.exec,
                       "run the algorithm in an adapter process 'CMD ARGS' (docs/adapter-protocol.md)");
        app.add_option("--container", o.container,
                       "run the adapter in this running container (docker exec -i)");
        app.add_option("--image", o.image, "create a container of this image for the run, then remove it");
        app.add_option("--mount", o.mounts, "HOST:CONTAINER[:ro] bind mount for --image (repeatable)");
        app.add_option("--transport", o.transport,
                       "payloads to an adapter: auto (shared memory when it maps the file, else the pipe), "
                       "pipe, or shm (required)")
            ->check(CLI::IsMember({"auto", "pipe", "shm"}));
        app.add_option(
            "--shm-dir", o.shm_dir,
            "HOST_DIR[:ADAPTER_DIR] folder for the shared-memory file (default: /dev/shm for --exec, "
            "a fresh folder in it mounted at /slamfuse-shm for --image; none for --container)");
        app.add_option("--frame-timeout", o.frame_timeout,
                       "seconds an external algorithm may take on one frame")
            ->check(CLI::NonNegativeNumber);
        app.add_option("--start-timeout", o.start_timeout,
                       "seconds an external adapter may take to answer its handshake and set up its "
                       "algorithm (0: no limit)")
            ->check(CLI::NonNegativeNumber)
            ->capture_default_str();
        app.add_flag("--restart-on-failure", o.drive.restart_on_failure,
                     "after a crash or timeout, start the algorithm again at the next frame");
        app.add_option("--from-frame", o.drive.from_frame, "give the algorithm frames from this id on");
        app.add_option("--max-frames", o.drive.max_frames, "give the algorithm at most this many frames");
        cli::add_input(app, io);
        cli::add_output(app, io);
        cli::add_quiet(app, io);
        int code = 0;
        if (!cli::parse(app, argc, argv, code)) return code;
        return run_tool(argc, argv, o, io);
    });
}
