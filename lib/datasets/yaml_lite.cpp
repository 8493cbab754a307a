#include "datasets/yaml_lite.hpp"

#include "datasets/text.hpp"

#include <fstream>

namespace slamfuse::datasets {
namespace {
std::string trim(const std::string& s) {
    const auto a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return {};
    const auto b = s.find_last_not_of(" \t\r");
    return s.substr(a, b - a + 1);
}
std::string strip_comment(const std::string& s) {
    const auto hash = s.find('#');
    return hash == std::string::npos ? s : s.substr(0, hash);
}
} // namespace

YamlLite read_yaml_lite(const std::string& path) {
    require_file(path, "calibration file");
    std::ifstream in(path);
    YamlLite y;
    y.path = path;
    std::string line, parent, open_key, open_text,
        block_key; // block_key: a key whose value is a "- [..]" block
    while (std::getline(in, line)) {
        line = strip_comment(line);
        if (!open_key.empty()) { // continuation of a [..] list
            open_text += " " + trim(line);
            if (line.find(']') != std::string::npos) {
                y.values[open_key] = open_text;
                open_key.clear();
            }
            continue;
        }
        if (trim(line).empty() || line[0] == '%' || trim(line) == "---") continue;
        if (!block_key.empty() &&
            trim(line).front() == '-') { // Kalibr matrices: one "- [a, b, c, d]" per row
            std::string row = trim(trim(line).substr(1));
            for (char& c : row)
                if (c == '[' || c == ']') c = ' ';
            std::string& v = y.values[block_key];
            v += (v.empty() ? "" : ", ") + row;
            continue;
        }
        block_key.clear();
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        const bool indented = line[0] == ' ' || line[0] == '\t';
        const std::string key = trim(line.substr(0, colon));
        const std::string value = trim(line.substr(colon + 1));
        if (!indented) parent.clear();
        const std::string full = indented && !parent.empty() ? parent + "." + key : key;
        if (value.empty()) {
            if (!indented)
                parent = key;
            else
                block_key = full;
            continue;
        }
        if (value.front() == '[' && value.find(']') == std::string::npos) {
            open_key = full;
            open_text = value;
            continue;
        }
        y.values[full] = value;
    }
    if (!open_key.empty()) throw DatasetError(path + ": unterminated list for '" + open_key + "'");
    return y;
}

std::string YamlLite::text(const std::string& key) const {
    const auto it = values.find(key);
    if (it == values.end()) throw DatasetError(path + ": no '" + key + "'");
    return it->second;
}

double YamlLite::number(const std::string& key) const {
    const auto v = numbers(key);
    if (v.size() != 1) throw DatasetError(path + ": '" + key + "' is not one number");
    return v[0];
}

std::vector<double> YamlLite::numbers(const std::string& key) const {
    std::string t = text(key);
    for (char& c : t)
        if (c == '[' || c == ']') c = ' ';
    try {
        return parse_numbers({0, t}, path + " '" + key + "'");
    } catch (const DatasetError&) {
        throw DatasetError(path + ": '" + key + "' is not a list of numbers");
    }
}

} // namespace slamfuse::datasets
