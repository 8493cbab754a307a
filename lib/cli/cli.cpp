#include "cli/cli.hpp"

#include "cli/progress.hpp"
#include "errors/report.hpp"
#include "slamfuse/version.hpp"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fcntl.h>
#include <system_error>
#include <unistd.h>

namespace slamfuse::cli {
namespace {

std::string g_tool = "slamfuse";

} // namespace

std::string_view tool_name() {
    return g_tool;
}

int run(std::string_view tool, const std::function<int()>& body) {
    g_tool = std::string(tool);
    return report_errors(tool, body);
}

int open_input(const std::string& path, bool force) {
    int fd = STDIN_FILENO;
    if (path != "-") {
        fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
        if (fd < 0) throw Failure("cannot open " + path + ": " + std::strerror(errno));
    }
    if (!force && ::isatty(fd))
        throw UsageError(
            "refusing to read a binary stream from a terminal: pipe one in, give -i FILE, or --force");
    return fd;
}

Output::Output(const std::string& path, bool force, const std::string& compress) : fd_(STDOUT_FILENO) {
    const stream::Compression by_name =
        path == "-" ? stream::Compression::None : stream::compression_of_path(path);
    compression_ = by_name;
    if (!compress.empty()) {
        const auto chosen = stream::parse_compression(compress);
        if (!chosen) throw UsageError("--compress " + compress + ": expected gzip, xz, zstd or none");
        if (by_name != stream::Compression::None && *chosen != by_name)
            throw UsageError("--compress " + compress + " and the name " + path + " (" +
                             std::string(stream::compression_name(by_name)) + ") disagree");
        compression_ = *chosen;
    }
    if (!force && path == "-" && ::isatty(fd_))
        throw UsageError(
            "refusing to write a binary stream to a terminal: redirect it, give -o FILE, or --force");
    if (path == "-") return;
    try {
        file_.emplace(path);
    } catch (const std::system_error& e) {
        throw Failure(e.what());
    }
    fd_ = file_->fd();
    cleanup_.emplace([this] { file_->discard(); });
}

Output::~Output() {
    cleanup_.reset();
    if (!file_ || committed_ || file_->temporary().empty() || std::uncaught_exceptions() == 0) return;
    // An error (not a signal): what was written goes out, as through a pipe. A stream without its end
    // record reads as truncated, so nothing is lost and nothing looks like a result.
    ::rename(file_->temporary().c_str(), file_->path().c_str());
}

void Output::commit() {
    if (!file_) return;
    try {
        file_->commit();
        committed_ = true;
    } catch (const std::system_error& e) {
        throw Failure(e.what());
    }
}

namespace {
void say(const char* kind, const std::string& message) {
    clear_progress_line();
    std::fprintf(stderr, "%s: %s: %s\n", g_tool.c_str(), kind, message.c_str());
}
} // namespace

void warn(const std::string& message) {
    say("warning", message);
}
void note(const std::string& message) {
    say("note", message);
}

stream::Provenance provenance(int argc, char** argv) {
    stream::Provenance p;
    p.tool = g_tool;
    p.version = kVersion;
    for (int i = 1; i < argc; ++i)
        p.args.emplace_back(argv[i]);
    // No wall-clock time by default, so that the same input and arguments give the same bytes;
    // SOURCE_DATE_EPOCH (the reproducible-builds convention) sets one.
    if (const char* epoch = std::getenv("SOURCE_DATE_EPOCH"); epoch && *epoch) {
        const std::time_t t = static_cast<std::time_t>(std::strtoll(epoch, nullptr, 10));
        char buf[32];
        std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
        p.started_utc = buf;
    }
    return p;
}

} // namespace slamfuse::cli
