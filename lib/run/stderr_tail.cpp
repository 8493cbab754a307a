#include "run/stderr_tail.hpp"

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <poll.h>
#include <system_error>
#include <unistd.h>

namespace slamfuse::run {

StderrTail::StderrTail(int fd, int sink_fd, std::size_t max_lines, std::size_t max_bytes)
    : fd_(fd), sink_fd_(sink_fd), max_lines_(max_lines), max_bytes_(max_bytes) {
    if (::pipe2(stop_, O_CLOEXEC) != 0) {
        ::close(fd_);
        throw std::system_error(errno, std::generic_category(), "pipe");
    }
    thread_ = std::thread([this] { drain(); });
}

StderrTail::~StderrTail() {
    const char stop = 0;
    while (::write(stop_[1], &stop, 1) < 0 && errno == EINTR) {
    }
    thread_.join();
    for (int fd : {fd_, stop_[0], stop_[1]})
        ::close(fd);
}

void StderrTail::drain() {
    char buf[4096];
    for (;;) {
        pollfd fds[2] = {{fd_, POLLIN, 0}, {stop_[0], POLLIN, 0}};
        if (::poll(fds, 2, -1) < 0) {
            if (errno == EINTR) continue;
            break;
        }
        if (fds[1].revents != 0) break;
        const ssize_t n = ::read(fd_, buf, sizeof buf);
        if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
        if (n <= 0) break;
        for (ssize_t done = sink_fd_ < 0 ? n : 0; done < n;) { // passed through whole, if at all
            const ssize_t w = ::write(sink_fd_, buf + done, static_cast<std::size_t>(n - done));
            if (w < 0 && errno == EINTR) continue;
            if (w <= 0) break;
            done += w;
        }
        keep(buf, static_cast<std::size_t>(n));
    }
    std::lock_guard lock(mutex_);
    ended_ = true;
    ended_cv_.notify_all();
}

void StderrTail::keep(const char* data, std::size_t size) {
    std::lock_guard lock(mutex_);
    tail_.append(data, size);
    if (tail_.size() > max_bytes_) {
        tail_.erase(0, tail_.size() - max_bytes_);
        const auto nl = tail_.find('\n');
        if (nl != std::string::npos && nl + 1 < tail_.size()) tail_.erase(0, nl + 1); // from a line's start
    }
    std::size_t lines = static_cast<std::size_t>(std::count(tail_.begin(), tail_.end(), '\n'));
    if (!tail_.empty() && tail_.back() != '\n') ++lines; // a line still being written
    for (; lines > max_lines_; --lines)
        tail_.erase(0, tail_.find('\n') + 1);
}

std::string StderrTail::text(std::chrono::milliseconds grace) {
    std::unique_lock lock(mutex_);
    ended_cv_.wait_for(lock, grace, [&] { return ended_; });
    std::string joined;
    std::size_t from = 0;
    while (from < tail_.size()) {
        std::size_t to = tail_.find('\n', from);
        if (to == std::string::npos) to = tail_.size();
        std::string line = tail_.substr(from, to - from);
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t'))
            line.pop_back();
        if (!line.empty()) joined += (joined.empty() ? "" : " | ") + line;
        from = to + 1;
    }
    return joined;
}

std::string stderr_clause(const std::string& text) {
    return text.empty() ? std::string() : "; its stderr: " + text;
}

} // namespace slamfuse::run
