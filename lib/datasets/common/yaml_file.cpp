#include "datasets/common/yaml_file.hpp"

#include "datasets/common/text.hpp"

#include <stdexcept>
#include <yaml-cpp/yaml.h>

namespace slamfuse::datasets {

namespace {

/// The node at a '.'-separated key path; an undefined node when absent. (yaml-cpp's operator[] on a
/// const node does not insert, and Node assignment rebinds: hence the reset.)
YAML::Node find(const YAML::Node& root, const std::string& key) {
    YAML::Node n;
    n.reset(root);
    std::size_t begin = 0;
    while (begin <= key.size()) {
        const std::size_t end = std::min(key.find('.', begin), key.size());
        if (!n.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
        const YAML::Node child = static_cast<const YAML::Node&>(n)[key.substr(begin, end - begin)];
        if (!child.IsDefined()) return child;
        n.reset(child);
        begin = end + 1;
    }
    return n;
}

/// Aliases make a node reachable many times: 8 lines of `&x [*w, *w, ...]` name 10^8 numbers while the
/// file holds 80. No calibration list comes near kMaxNodes; beyond it the list is refused.
constexpr std::size_t kMaxNodes = 4096;

/// Throws std::length_error beyond kMaxNodes nodes visited (YAML::Exception for a non-number).
void flatten(const YAML::Node& n, std::vector<double>& out, std::size_t& visited) {
    if (++visited > kMaxNodes) throw std::length_error("too many entries");
    if (n.IsSequence()) {
        for (const YAML::Node& item : n)
            flatten(item, out, visited);
        return;
    }
    out.push_back(n.as<double>());
}

} // namespace

YamlFile::YamlFile(const std::string& path) : path_(path) {
    require_file(path, "calibration file");
    try {
        root_ = std::make_shared<const YAML::Node>(YAML::LoadFile(path));
    } catch (const YAML::Exception& e) {
        throw DatasetError(path + ":" + std::to_string(e.mark.line + 1) + ": YAML error: " + e.msg);
    }
}

bool YamlFile::has(const std::string& key) const {
    return find(*root_, key).IsDefined();
}

std::string YamlFile::text(const std::string& key) const {
    const YAML::Node n = find(*root_, key);
    if (!n.IsDefined()) throw DatasetError(path_ + ": no '" + key + "'");
    if (!n.IsScalar()) throw DatasetError(path_ + ": '" + key + "' is not a single value");
    return n.Scalar();
}

double YamlFile::number(const std::string& key) const {
    const auto v = numbers(key);
    if (v.size() != 1 || find(*root_, key).IsSequence())
        throw DatasetError(path_ + ": '" + key + "' is not one number");
    return v[0];
}

std::vector<double> YamlFile::numbers(const std::string& key) const {
    const YAML::Node n = find(*root_, key);
    if (!n.IsDefined()) throw DatasetError(path_ + ": no '" + key + "'");
    std::vector<double> out;
    std::size_t visited = 0;
    try {
        flatten(n, out, visited);
    } catch (const YAML::Exception&) {
        throw DatasetError(path_ + ": '" + key + "' is not a list of numbers");
    } catch (const std::length_error&) {
        throw DatasetError(path_ + ": '" + key + "' has more than " + std::to_string(kMaxNodes) +
                           " entries (aliases repeated?); not a calibration list");
    }
    return out;
}

} // namespace slamfuse::datasets
