#include "run/docker.hpp"

#include "errors/errors.hpp"
#include "run/process.hpp"
#include "run/runner.hpp"

#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <mutex>
#include <set>
#include <sys/wait.h>
#include <system_error>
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

std::string host_name() {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    std::string name = host;
    for (char& c : name) // a container name is [a-zA-Z0-9][a-zA-Z0-9_.-]*
        if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '-';
    return name.empty() ? "host" : name.substr(0, 40);
}

/// The names of the containers this process has made or is making.
struct Live {
    std::mutex mutex;
    std::set<std::string> names;
};
Live& live() {
    static Live* l = new Live; // never destroyed: a signal's clean-up may run at exit
    return *l;
}

void remove_by_name(const std::string& name) noexcept {
    try {
        docker({"rm", "-f", name});
    } catch (...) {
    }
}

/// Waits for "done" on its stdin; anything else (the pipe ended: we were killed) removes the container,
/// then the folder (if any).
std::vector<std::string> guard_command(const std::string& name, const std::string& folder) {
    return {"sh",
            "-c",
            "read word; [ \"$word\" = done ] || { \"$0\" rm -f \"$1\"; [ -z \"$2\" ] || rm -rf \"$2\"; }",
            docker_program(),
            name,
            folder};
}

} // namespace

std::string unique_container_name() {
    unsigned long long random = 0;
    std::ifstream("/dev/urandom", std::ios::binary).read(reinterpret_cast<char*>(&random), sizeof random);
    char suffix[40];
    std::snprintf(suffix, sizeof suffix, "-%ld-%016llx", static_cast<long>(::getpid()), random);
    return "slamfuse-run-" + host_name() + suffix;
}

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

RunContainer::RunContainer(const std::string& image, const std::vector<std::string>& mounts,
                           const std::string& guarded_folder) {
    check_daemon();
    if (docker({"image", "inspect", "--format", "{{.Id}}", image}).status != 0)
        cannot("no image '" + image +
               "' in the local docker (slam-run never pulls: build, load or import it first)");
    name_ = unique_container_name();
    // The guard first: from here on, however slam-run ends, the container goes.
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) cannot("cannot make a pipe for the container's guard");
    try {
        guard_pid_ = spawn_detached(guard_command(name_, guarded_folder), fds[0]);
    } catch (const std::system_error& e) {
        ::close(fds[0]);
        ::close(fds[1]);
        cannot(std::string("cannot start the container's guard: ") + e.what());
    }
    ::close(fds[0]);
    guard_pipe_ = fds[1];
    {
        const std::lock_guard lock(live().mutex);
        live().names.insert(name_);
    }
    std::vector<std::string> args{"run",
                                  "-d",
                                  "--rm",
                                  "--network",
                                  "none",
                                  "--pull",
                                  "never",
                                  "--name",
                                  name_,
                                  "--label",
                                  "slamfuse.run=" + name_,
                                  "--label",
                                  "slamfuse.host=" + host_name()};
    for (const std::string& m : mounts) {
        args.push_back("-v");
        args.push_back(m);
    }
    args.push_back(image);
    const Captured run = docker(args);
    if (run.status != 0) {
        remove();
        cannot("cannot start a container from image '" + image + "': " + first_line(run.err));
    }
    const Captured state =
        docker({"inspect", "--type", "container", "--format", "{{.State.Running}}", name_});
    if (state.out.substr(0, 4) != "true") {
        remove();
        cannot("the container of image '" + image +
               "' stopped at once: its default command must keep it running (e.g. slam-adapter --idle)");
    }
}

RunContainer::~RunContainer() {
    remove();
}

void remove_run_containers() noexcept {
    std::set<std::string> names;
    {
        const std::lock_guard lock(live().mutex);
        names = live().names;
    }
    for (const std::string& name : names)
        remove_by_name(name);
}

void RunContainer::remove() noexcept {
    if (removed_.exchange(true)) return;
    remove_by_name(name_);
    {
        const std::lock_guard lock(live().mutex);
        live().names.erase(name_);
    }
    if (guard_pipe_ >= 0) {
        [[maybe_unused]] const ssize_t n = ::write(guard_pipe_, "done\n", 5);
        ::close(guard_pipe_);
        ::waitpid(guard_pid_, nullptr, 0);
    }
}

} // namespace slamfuse::run
