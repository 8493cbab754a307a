#include "datasets/common/stamps.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <stdexcept>
#include <string_view>

namespace slamfuse::datasets {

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

std::int64_t stamp_at(StampParser parse, const std::string& text, const std::string& path, std::size_t line) {
    try {
        return parse(text);
    } catch (const std::invalid_argument& e) {
        throw DatasetError(at(path, line) + ": " + e.what());
    }
}

std::vector<std::int64_t> read_stamp_lines(const std::string& path, StampParser parse) {
    std::vector<std::int64_t> out;
    for (const Line& l : read_lines(path))
        out.push_back(stamp_at(parse, l.text, path, l.number));
    return out;
}

void require_increasing(const std::vector<std::int64_t>& stamps, const std::string& path) {
    for (std::size_t i = 1; i < stamps.size(); ++i)
        if (stamps[i] <= stamps[i - 1])
            throw DatasetError(path + ": timestamps do not increase at entry " + std::to_string(i + 1));
}

} // namespace slamfuse::datasets
