#pragma once
// Text files of the datasets: lines, fields, numbers, and "file:line" for errors.
#include "datasets/common/errors.hpp"
#include "datasets/common/files.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Non-empty lines that do not start with '#', without trailing CR.
struct Line {
    std::size_t number; // 1-based line number in the file
    std::string text;
};
std::vector<Line> read_lines(const std::string& path);

/// Whitespace- or comma-separated numbers of one line; a field that is no finite number throws, naming
/// file:line.
std::vector<double> parse_numbers(const Line& line, const std::string& path);
/// Splits on whitespace and commas.
std::vector<std::string> split_fields(const std::string& text);

/// "file:line: message" for errors.
std::string at(const std::string& path, std::size_t line);

} // namespace slamfuse::datasets
