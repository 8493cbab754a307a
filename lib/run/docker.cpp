#include "run/docker.hpp"

#include "errors/errors.hpp"
#include "run/process.hpp"
#include "run/runner.hpp"

#include <cstdlib>
#include <unistd.h>

namespace slamfuse::run {

namespace {

[[noreturn]] void cannot(const std::string& what) {
    throw Failure(what, kCannotStart);
}

std::string first_line(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    if (line.starts_with("Error response from daemon: ")) line = line.substr(28);
    return line;
}

Captured docker(std::vector<std::string> args) {
    args.insert(args.begin(), docker_program());
    Captured c = capture(args);
    if (c.status == -1 && c.out.empty())
        cannot("cannot run the docker client '" + docker_program() + "' (" + first_line(c.err) +
               "); install docker.io or set SLAMFUSE_DOCKER");
    return c;
}

/// The daemon must answer before anything else is asked of it.
void check_daemon() {
    const Captured c = docker({"version", "--format", "{{.Server.Version}}"});
    if (c.status != 0 || c.out.empty()) {
        const char* host = std::getenv("DOCKER_HOST");
        cannot(std::string("the docker daemon is not running or not reachable") +
               (host ? std::string(" at DOCKER_HOST=") + host : std::string(" (DOCKER_HOST is not set)")) +
               ": " + first_line(c.err));
    }
}

} // namespace

std::string docker_program() {
    const char* program = std::getenv("SLAMFUSE_DOCKER");
    return program && *program ? program : "docker";
}

void check_container(const std::string& name) {
    check_daemon();
    const Captured c = docker({"inspect", "--type", "container", "--format", "{{.State.Running}}", name});
    if (c.status != 0) cannot("no container named '" + name + "' (" + first_line(c.err) + ")");
    if (c.out.substr(0, 4) != "true") cannot("container '" + name + "' exists but is not running");
}

std::vector<std::string> exec_command(const std::string& container, const std::vector<std::string>& argv) {
    std::vector<std::string> command{docker_program(), "exec", "-i", container};
    command.insert(command.end(), argv.begin(), argv.end());
    return command;
}

RunContainer::RunContainer(const std::string& image, const std::vector<std::string>& mounts) {
    check_daemon();
    if (docker({"image", "inspect", "--format", "{{.Id}}", image}).status != 0)
        cannot("no image '" + image +
               "' in the local docker (slam-run never pulls: build, load or import it first)");
    name_ = "slamfuse-run-" + std::to_string(::getpid());
    std::vector<std::string> args{"run", "-d", "--network", "none", "--pull", "never", "--name", name_};
    for (const std::string& m : mounts) {
        args.push_back("-v");
        args.push_back(m);
    }
    args.push_back(image);
    const Captured run = docker(args);
    if (run.status != 0) {
        docker({"rm", "-f", name_});
        cannot("cannot start a container from image '" + image + "': " + first_line(run.err));
    }
    const Captured state =
        docker({"inspect", "--type", "container", "--format", "{{.State.Running}}", name_});
    if (state.out.substr(0, 4) != "true") {
        docker({"rm", "-f", name_});
        cannot("the container of image '" + image +
               "' stopped at once: its default command must keep it running (e.g. slam-adapter --idle)");
    }
}

RunContainer::~RunContainer() {
    try {
        docker({"rm", "-f", name_});
    } catch (...) {
    }
}

} // namespace slamfuse::run
