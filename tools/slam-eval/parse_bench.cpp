// trajectory-parse-bench FILE... [--repeats N]: in-process parse time of trajectory files per data line,
// read_trajectory (file read, checks, poses) against the baseline of the same run: reading the same file
// and converting every number of it with a plain std::from_chars loop. Median of N; prints JSON
// (scripts/bench-startup.sh).
#include "geometry/trajectory_io.hpp"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace slamfuse;

namespace {

/// The whole file in one read of its size.
std::string read_file(const std::string& path) {
    struct stat info {};
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0 || ::fstat(fd, &info) != 0) throw std::runtime_error(path + ": cannot open");
    std::string text(static_cast<std::size_t>(info.st_size), '\0');
    const ssize_t n = ::read(fd, text.data(), text.size());
    ::close(fd);
    if (n != info.st_size) throw std::runtime_error(path + ": cannot read");
    return text;
}

/// Every number of every data line through std::from_chars; returns their sum (kept, so not optimised
/// away) and counts the data lines and numbers.
double from_chars_loop(const std::string& text, std::size_t& lines, std::size_t& numbers) {
    double sum = 0;
    lines = numbers = 0;
    const char* p = text.data();
    const char* const end = p + text.size();
    while (p < end) {
        const char* eol = static_cast<const char*>(std::memchr(p, '\n', end - p));
        if (!eol) eol = end;
        const char* q = p;
        while (q < eol && (*q == ' ' || *q == '\t'))
            ++q;
        if (q < eol && *q != '#' && *q != '\r') {
            ++lines;
            while (q < eol) {
                while (q < eol && (*q == ' ' || *q == '\t' || *q == ',' || *q == '\r'))
                    ++q;
                if (q == eol) break;
                double v = 0;
                const auto [next, ec] = std::from_chars(q, eol, v);
                if (ec != std::errc()) throw std::runtime_error("baseline: not a number");
                sum += v;
                ++numbers;
                q = next;
            }
        }
        p = eol + 1;
    }
    return sum;
}

template <class F> double median_ns(int repeats, F&& f) {
    std::vector<double> t;
    for (int i = 0; i < repeats; ++i) {
        const auto start = std::chrono::steady_clock::now();
        f();
        t.push_back(
            std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - start).count());
    }
    std::sort(t.begin(), t.end());
    return t[t.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    int repeats = 21;
    for (int i = 1; i < argc; ++i) {
        if (std::string(argv[i]) == "--repeats" && i + 1 < argc)
            repeats = std::max(1, std::atoi(argv[++i]));
        else
            files.push_back(argv[i]);
    }
    if (files.empty()) {
        std::fprintf(stderr, "usage: trajectory-parse-bench FILE... [--repeats N]\n");
        return 2;
    }
    try {
        std::size_t lines = 0, numbers = 0, poses = 0;
        double sink = 0;
        const double parse = median_ns(repeats, [&] {
            poses = 0;
            for (const std::string& f : files)
                poses += geometry::read_trajectory(f).size();
        });
        const double baseline = median_ns(repeats, [&] {
            lines = numbers = 0;
            for (const std::string& f : files) {
                std::size_t l = 0, n = 0;
                sink += from_chars_loop(read_file(f), l, n);
                lines += l;
                numbers += n;
            }
        });
        std::printf(
            "{\"files\": %zu, \"lines\": %zu, \"numbers\": %zu, \"poses\": %zu, \"repeats\": %d,\n"
            " \"parse_ns_per_line\": %.1f, \"from_chars_ns_per_line\": %.1f, \"parse_over_from_chars\": "
            "%.3f, \"sink\": %.6g}\n",
            files.size(), lines, numbers, poses, repeats, parse / lines, baseline / lines, parse / baseline,
            sink);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "trajectory-parse-bench: error: %s\n", e.what());
        return 1;
    }
    return 0;
}
