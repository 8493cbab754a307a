#include "cli/cli.hpp"

#include "errors/report.hpp"
#include "slamfuse/version.hpp"

#include <cerrno>
#include <chrono>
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

double now_s() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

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

Progress::Progress(std::string label, std::uint64_t total)
    : label_(std::move(label)), total_(total), enabled_(::isatty(STDERR_FILENO) != 0), started_(now_s()) {}

Progress::~Progress() {
    finish();
}

void Progress::update(std::uint64_t done) {
    if (!enabled_) return;
    const double t = now_s();
    if (t - last_ < 0.2) return;
    last_ = t;
    shown_ = true;
    const double rate = done / std::max(t - started_, 1e-9);
    if (total_ > 0)
        std::fprintf(stderr, "\r%s: %s %llu/%llu (%.0f%%, %.1f/s)   ", g_tool.c_str(), label_.c_str(),
                     static_cast<unsigned long long>(done), static_cast<unsigned long long>(total_),
                     100.0 * done / total_, rate);
    else
        std::fprintf(stderr, "\r%s: %s %llu (%.1f/s)   ", g_tool.c_str(), label_.c_str(),
                     static_cast<unsigned long long>(done), rate);
}

void Progress::finish() {
    if (shown_) std::fprintf(stderr, "\r\033[K");
    shown_ = false;
}

} // namespace slamfuse::cli
