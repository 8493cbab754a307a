#include "fuzz/json_checks.hpp"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

namespace slamfuse::fuzz {

std::string type_of(const nlohmann::json& j) {
    if (j.is_number()) return "a number";
    if (j.is_string()) return "a string";
    if (j.is_boolean()) return "a boolean";
    if (j.is_array()) return "an array";
    if (j.is_object()) return "an object";
    return "null";
}

void fail(const std::string& path, const std::string& message) {
    throw ConfigError(path, message);
}

double in_range(const ParamSpec& spec, double v, const std::string& path) {
    if (v < spec.min || v > spec.max) {
        std::ostringstream os;
        os << "value " << v << " out of range [" << spec.min << ", " << spec.max << "] for " << spec.name;
        fail(path, os.str());
    }
    if (spec.integer && v != std::floor(v)) {
        std::ostringstream os;
        os << spec.name << " must be an integer, got " << v;
        fail(path, os.str());
    }
    return v;
}

} // namespace slamfuse::fuzz
