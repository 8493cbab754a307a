#pragma once
// Calibration files in YAML (EuRoC sensor.yaml, Kalibr camchain) read with yaml-cpp, which stays inside
// yaml_file.cpp. Keys are paths through nested maps, "T_BS.data" or "cam0.intrinsics"; a list of numbers
// may be nested (Kalibr writes a 4x4 matrix as four "- [a, b, c, d]" rows) and is read flattened.
#include <memory>
#include <string>
#include <vector>

namespace YAML {
class Node;
}

namespace slamfuse::datasets {

class YamlFile {
  public:
    /// Parses the file; throws DatasetError naming it (missing, or "PATH:LINE: YAML error: ...").
    explicit YamlFile(const std::string& path);

    const std::string& path() const { return path_; }
    bool has(const std::string& key) const;
    /// Throw DatasetError naming the file and key when it is missing or of another kind.
    std::string text(const std::string& key) const;
    double number(const std::string& key) const;
    std::vector<double> numbers(const std::string& key) const;

  private:
    std::string path_;
    std::shared_ptr<const YAML::Node> root_;
};

} // namespace slamfuse::datasets
