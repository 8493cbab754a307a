#include "datasets/common/text.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace slamfuse::datasets {

bool is_file(const std::string& path) {
    std::error_code ec;
    return fs::is_regular_file(path, ec);
}
bool is_dir(const std::string& path) {
    std::error_code ec;
    return fs::is_directory(path, ec);
}
void require_file(const std::string& path, const std::string& what) {
    if (!is_file(path)) throw DatasetError(path + ": missing " + what);
}
void require_dir(const std::string& path, const std::string& what) {
    if (!is_dir(path)) throw DatasetError(path + ": missing " + what + " folder");
}

std::string at(const std::string& path, std::size_t line) {
    return path + ":" + std::to_string(line);
}

std::vector<Line> read_lines(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw DatasetError(path + ": cannot open");
    std::vector<Line> lines;
    std::string text;
    for (std::size_t n = 1; std::getline(in, text); ++n) {
        if (!text.empty() && text.back() == '\r') text.pop_back();
        const auto first = text.find_first_not_of(" \t");
        if (first == std::string::npos || text[first] == '#') continue;
        lines.push_back({n, std::move(text)});
    }
    if (in.bad()) throw DatasetError(path + ": read error");
    return lines;
}

std::vector<std::string> split_fields(const std::string& text) {
    std::vector<std::string> out;
    std::string cur;
    for (char c : text) {
        if (c == ' ' || c == '\t' || c == ',') {
            if (!cur.empty()) out.push_back(std::move(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(std::move(cur));
    return out;
}

std::vector<double> parse_numbers(const Line& line, const std::string& path) {
    std::vector<double> out;
    for (const std::string& f : split_fields(line.text)) {
        double v = 0;
        const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
        if (ec != std::errc() || p != f.data() + f.size())
            throw DatasetError(at(path, line.number) + ": '" + f + "' is not a number");
        out.push_back(v);
    }
    return out;
}

namespace {
std::int64_t parse_int(std::string_view s, const std::string& whole) {
    std::int64_t v = 0;
    const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || s.empty())
        throw std::invalid_argument("'" + whole + "' is not a timestamp");
    return v;
}
/// Fraction digits to ns: "17474" -> 174740000.
std::int64_t fraction_ns(std::string_view digits, const std::string& whole) {
    if (digits.size() > 9) digits = digits.substr(0, 9);
    std::int64_t v = digits.empty() ? 0 : parse_int(digits, whole);
    for (std::size_t i = digits.size(); i < 9; ++i)
        v *= 10;
    return v;
}
} // namespace

std::int64_t parse_datetime_ns(const std::string& text) {
    std::tm tm{};
    int sec_int = 0;
    if (std::sscanf(text.c_str(), "%d-%d-%d %d:%d:%d", &tm.tm_year, &tm.tm_mon, &tm.tm_mday, &tm.tm_hour,
                    &tm.tm_min, &sec_int) != 6)
        throw std::invalid_argument("'" + text + "' is not a date and time");
    tm.tm_year -= 1900;
    tm.tm_mon -= 1;
    tm.tm_sec = sec_int;
    const std::int64_t secs = ::timegm(&tm);
    const auto dot = text.find('.');
    const std::int64_t frac =
        dot == std::string::npos ? 0 : fraction_ns(std::string_view(text).substr(dot + 1), text);
    return secs * 1'000'000'000 + frac;
}

std::int64_t parse_seconds_ns(const std::string& text) {
    const std::string_view s(text);
    const auto dot = s.find('.');
    if (s.find_first_of("eE") != std::string_view::npos) {
        // Exponent notation (e.g. KITTI times.txt "1.037359e-01"): only microsecond-level precision matters
        // there.
        double v = 0;
        const auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        if (ec != std::errc() || p != s.data() + s.size())
            throw std::invalid_argument("'" + text + "' is not a time");
        return static_cast<std::int64_t>(std::llround(v * 1e9));
    }
    const bool negative = !s.empty() && s[0] == '-';
    const std::int64_t whole = dot == 0 ? 0 : parse_int(s.substr(0, dot), text);
    const std::int64_t frac = dot == std::string_view::npos ? 0 : fraction_ns(s.substr(dot + 1), text);
    return whole * 1'000'000'000 + (negative ? -frac : frac);
}

std::int64_t parse_int_ns(const std::string& text) {
    return parse_int(text, text);
}

} // namespace slamfuse::datasets

namespace slamfuse::datasets {
std::vector<std::string> list_files(const std::string& dir, const std::string& ext) {
    require_dir(dir, "data");
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
        const std::string name = e.path().filename().string();
        if (e.is_regular_file() && name.size() > ext.size() && name.ends_with(ext))
            out.push_back(e.path().string());
    }
    std::sort(out.begin(), out.end());
    return out;
}
std::string join(const std::string& a, const std::string& b) {
    if (a.empty()) return b;
    return a.back() == '/' ? a + b : a + "/" + b;
}
} // namespace slamfuse::datasets
