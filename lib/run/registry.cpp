#include "run/registry.hpp"

#include "cli/cli.hpp"

#include <algorithm>
#include <map>
#include <sstream>
#include <stdexcept>

namespace slamfuse::run {

namespace {
std::map<std::string, AlgorithmInfo>& table() {
    static std::map<std::string, AlgorithmInfo> algorithms; // built on first use: safe during static init
    return algorithms;
}
} // namespace

bool register_algorithm(AlgorithmInfo info) {
    const std::string name = info.name;
    if (!table().emplace(name, std::move(info)).second)
        throw std::logic_error("algorithm '" + name + "' registered twice");
    return true;
}

std::vector<const AlgorithmInfo*> algorithms() {
    std::vector<const AlgorithmInfo*> all;
    for (const auto& [name, info] : table())
        all.push_back(&info);
    return all;
}

const AlgorithmInfo* find_algorithm(const std::string& name) {
    const auto it = table().find(name);
    return it == table().end() ? nullptr : &it->second;
}

const AlgorithmInfo& require_algorithm(const std::string& name) {
    if (const AlgorithmInfo* info = find_algorithm(name)) return *info;
    std::string known;
    for (const AlgorithmInfo* info : algorithms())
        known += (known.empty() ? "" : ", ") + info->name;
    throw cli::UsageError("unknown algorithm '" + name + "' (built in: " + known + "; see --list)");
}

std::string describe_algorithms() {
    std::ostringstream out;
    for (const AlgorithmInfo* info : algorithms()) {
        out << info->name << ": " << info->summary << "\n  sensors:";
        if (info->sensors.empty()) out << " none";
        out << "\n";
        for (const SensorNeed& need : info->sensors)
            out << "    " << stream::to_string(need.kind) << (need.required ? " (required)" : " (optional)")
                << ": " << need.help << "\n";
        out << "  parameters:" << (info->params.empty() ? " none" : "") << "\n";
        for (const ParamSpec& p : info->params)
            out << "    " << p.name << " = " << p.default_value << ": " << p.help << "\n";
    }
    return out.str();
}

bool consumes(const AlgorithmInfo& info, stream::SensorKind kind) {
    return std::any_of(info.sensors.begin(), info.sensors.end(),
                       [&](const SensorNeed& need) { return need.kind == kind; });
}

} // namespace slamfuse::run
