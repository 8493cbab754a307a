#pragma once
// Parameter values of one perturbation on one frame, after per-frame evaluation.
#include <map>
#include <stdexcept>
#include <string>

namespace slamfuse::fuzz {

using Values = std::map<std::string, double>;

inline double get(const Values& values, const std::string& name) {
    const auto it = values.find(name);
    if (it == values.end()) throw std::logic_error("perturbation parameter " + name + " missing");
    return it->second;
}

} // namespace slamfuse::fuzz
