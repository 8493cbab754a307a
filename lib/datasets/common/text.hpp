#pragma once
// Small text helpers shared by the dataset readers: checked file access, lines, numbers, timestamps.
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// A bad or missing input; the message names the file. Tools print it once and exit 1.
class DatasetError : public std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Throws DatasetError unless `path` is an existing regular file / folder. `what` says what it is.
void require_file(const std::string& path, const std::string& what);
void require_dir(const std::string& path, const std::string& what);
bool is_file(const std::string& path);
bool is_dir(const std::string& path);

/// Non-empty lines that do not start with '#', without trailing CR.
struct Line {
    std::size_t number; // 1-based line number in the file
    std::string text;
};
std::vector<Line> read_lines(const std::string& path);

/// Whitespace- or comma-separated numbers of one line; a field that is no number throws, naming file:line.
std::vector<double> parse_numbers(const Line& line, const std::string& path);
/// Splits on whitespace and commas.
std::vector<std::string> split_fields(const std::string& text);

/// "2011-09-26 13:10:51.174740992" (UTC, nanosecond fraction) to ns since the epoch.
std::int64_t parse_datetime_ns(const std::string& text);
/// Decimal seconds "1341841873.405959" to integer ns, exactly (no floating-point rounding).
std::int64_t parse_seconds_ns(const std::string& text);
/// Integer nanoseconds "1403715274312143104".
std::int64_t parse_int_ns(const std::string& text);

/// "file:line: message" for errors.
std::string at(const std::string& path, std::size_t line);

} // namespace slamfuse::datasets

namespace slamfuse::datasets {
/// Regular files in `dir` whose names end in `ext` (".png"), sorted by name; full paths.
std::vector<std::string> list_files(const std::string& dir, const std::string& ext);
/// Joins path parts with '/'.
std::string join(const std::string& a, const std::string& b);
} // namespace slamfuse::datasets
