#include "datasets/common/stamps.hpp"

#include "geometry/trajectory_io.hpp"

#include <charconv>
#include <climits>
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
constexpr std::int64_t kGiga = 1'000'000'000;
} // namespace

std::int64_t parse_datetime_ns(const std::string& text) {
    // Widths bound every field (no int overflow); what follows the seconds is nothing or ".digits".
    int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0, used = 0;
    const bool fields = std::sscanf(text.c_str(), "%4d-%2d-%2d %2d:%2d:%2d%n", &year, &month, &day, &hour,
                                    &minute, &second, &used) == 6;
    const std::string_view rest = fields ? std::string_view(text).substr(used) : std::string_view();
    const std::string_view digits = rest.empty() ? rest : rest.substr(1);
    const bool fraction_ok =
        rest.empty() || (rest[0] == '.' && !digits.empty() &&
                         digits.find_first_not_of("0123456789") == std::string_view::npos);
    if (!fields || !fraction_ok || month < 1 || month > 12 || day < 1 || day > 31 || hour < 0 || hour > 23 ||
        minute < 0 || minute > 59 || second < 0 || second > 60)
        throw std::invalid_argument("'" + text + "' is not a date and time (YYYY-MM-DD hh:mm:ss.fraction)");
    std::tm tm{};
    tm.tm_year = year - 1900;
    tm.tm_mon = month - 1;
    tm.tm_mday = day;
    tm.tm_hour = hour;
    tm.tm_min = minute;
    tm.tm_sec = second;
    const std::int64_t secs = ::timegm(&tm);
    if (secs >= INT64_MAX / kGiga || secs <= INT64_MIN / kGiga) // ns since 1970 reach the years 1678-2262
        throw std::invalid_argument("'" + text + "' is out of range (years 1678-2262)");
    std::int64_t frac = 0; // the first 9 digits: ns
    for (std::size_t i = 0; i < 9; ++i)
        frac = frac * 10 + (i < digits.size() ? digits[i] - '0' : 0);
    return secs * kGiga + frac;
}

std::int64_t parse_seconds_ns(const std::string& text) {
    return geometry::parse_scaled_1e9(text); // exact decimal (also "1.037359e-01"), range-checked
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
