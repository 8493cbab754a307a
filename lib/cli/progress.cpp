#include "cli/progress.hpp"

#include "cli/cli.hpp"
#include "stream/reader.hpp"

#include <chrono>
#include <cstdio>
#include <sys/stat.h>
#include <unistd.h>

namespace slamfuse::cli {
namespace {

constexpr double kInterval = 0.1; // s between drawings: at most 10 a second

Progress* g_on_screen = nullptr; // the Progress whose line is drawn and not ended

double now_s() {
    using namespace std::chrono;
    return duration<double>(steady_clock::now().time_since_epoch()).count();
}

/// "42 s", "3:07", "1:02:03".
std::string duration_text(double seconds) {
    const auto s = static_cast<long long>(seconds + 0.5);
    char text[32];
    if (s < 60)
        std::snprintf(text, sizeof text, "%lld s", s);
    else if (s < 3600)
        std::snprintf(text, sizeof text, "%lld:%02lld", s / 60, s % 60);
    else
        std::snprintf(text, sizeof text, "%lld:%02lld:%02lld", s / 3600, s / 60 % 60, s % 60);
    return text;
}

} // namespace

bool progress_wanted(bool quiet, bool stream_on_stdout) {
    if (quiet || ::isatty(STDERR_FILENO) == 0) return false;
    struct stat st {};
    if (stream_on_stdout && ::fstat(STDOUT_FILENO, &st) == 0 &&
        (S_ISFIFO(st.st_mode) || S_ISSOCK(st.st_mode)))
        return false;
    return true;
}

Progress stream_progress(int input_fd, bool quiet, bool stream_on_stdout) {
    const bool shown = progress_wanted(quiet, stream_on_stdout);
    return Progress(shown, shown ? stream::count_frames(input_fd).value_or(0) : 0);
}

Progress::Progress(bool enabled, std::uint64_t total, std::string unit)
    : enabled_(enabled), total_(total), unit_(std::move(unit)), started_(now_s()) {}

Progress::~Progress() {
    clear();
}

void Progress::update(std::uint64_t done) {
    done_ = done;
    if (!enabled_) return;
    const double t = now_s();
    if (t - drawn_at_ < kInterval) return;
    draw(t, false);
}

void Progress::record(const stream::Record& r) {
    if (frames_.add(r.header.type, r.header.frame_id)) update(frames_.frames());
}

void Progress::draw(double now, bool final) {
    const double elapsed = now - started_;
    const auto done = static_cast<unsigned long long>(done_), total = static_cast<unsigned long long>(total_);
    std::string line = std::string(tool_name()) + ": " + std::to_string(done);
    if (total_ > 0) line += "/" + std::to_string(total);
    line += " " + unit_;
    if (final)
        line += " in " + duration_text(elapsed);
    else if (total_ > 0)
        line += " (" + std::to_string(100 * done / total) + "%)";
    char rate[48] = "";
    if (elapsed >= kInterval && done_ > 0) {
        const double per_s = double(done_) / elapsed;
        std::snprintf(rate, sizeof rate, ", %.1f %s/s", per_s, unit_.c_str());
        line += rate;
        if (!final && total_ > done_) line += ", " + duration_text(double(total_ - done_) / per_s) + " left";
    }
    // \r to column 0, the text, then erase what a longer earlier line left (EL, "\033[K").
    std::fprintf(stderr, "\r%s\033[K%s", line.c_str(), final ? "\n" : "");
    std::fflush(stderr);
    drawn_ = true;
    drawn_at_ = now;
    on_screen_ = !final;
    g_on_screen = on_screen_ ? this : (g_on_screen == this ? nullptr : g_on_screen);
}

void Progress::finish() {
    if (enabled_ && drawn_) draw(now_s(), true);
    enabled_ = false;
}

void Progress::clear() {
    if (!on_screen_) return;
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    on_screen_ = false;
    drawn_at_ = -kNever; // the next update draws at once
    if (g_on_screen == this) g_on_screen = nullptr;
}

void clear_progress_line() {
    if (g_on_screen) g_on_screen->clear();
}

} // namespace slamfuse::cli
