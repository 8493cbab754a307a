#include "datasets/common/text.hpp"

#include <charconv>
#include <cmath>
#include <fstream>

namespace slamfuse::datasets {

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
        if (ec != std::errc() || p != f.data() + f.size() ||
            !std::isfinite(v)) // from_chars reads "nan", "inf"
            throw DatasetError(at(path, line.number) + ": '" + f + "' is not a number");
        out.push_back(v);
    }
    return out;
}

} // namespace slamfuse::datasets
