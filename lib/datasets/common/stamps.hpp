#pragma once
// Timestamps as the datasets write them, to integer nanoseconds.
#include "datasets/common/text.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// "2011-09-26 13:10:51.174740992" (UTC, nanosecond fraction) to ns since the epoch.
std::int64_t parse_datetime_ns(const std::string& text);
/// Decimal seconds "1341841873.405959" (or "1.037359e-01") to integer ns, exactly:
/// geometry::parse_scaled_1e9.
std::int64_t parse_seconds_ns(const std::string& text);
/// Integer nanoseconds "1403715274312143104".
std::int64_t parse_int_ns(const std::string& text);

/// One of the parsers above; they throw std::invalid_argument.
using StampParser = std::int64_t (*)(const std::string&);

/// `parse(text)`, its error as DatasetError naming `path`:`line`.
std::int64_t stamp_at(StampParser parse, const std::string& text, const std::string& path, std::size_t line);

/// A file of one stamp a line (KITTI timestamps.txt, times.txt).
std::vector<std::int64_t> read_stamp_lines(const std::string& path, StampParser parse);

/// Throws DatasetError naming `path` unless stamps strictly increase.
void require_increasing(const std::vector<std::int64_t>& stamps, const std::string& path);

} // namespace slamfuse::datasets
