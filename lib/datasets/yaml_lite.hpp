#pragma once
// Just enough YAML for Kalibr/EuRoC sensor files: `key: value`, `key: [a, b, ...]` (possibly over several
// lines), one level of nesting (`T_BS:` then `  data: [...]`), addressed as "T_BS.data", and Kalibr's
// block matrices (`  T_cam_imu:` then `  - [a, b, c, d]` rows), read as one list of numbers.
#include <map>
#include <string>
#include <vector>

namespace slamfuse::datasets {

struct YamlLite {
    std::string path;
    std::map<std::string, std::string> values; // "key" or "parent.key" -> raw text (lists keep brackets)

    bool has(const std::string& key) const { return values.contains(key); }
    std::string text(const std::string& key) const; // throws DatasetError naming the file and key
    double number(const std::string& key) const;
    std::vector<double> numbers(const std::string& key) const; // a [..] list
};

YamlLite read_yaml_lite(const std::string& path);

} // namespace slamfuse::datasets
