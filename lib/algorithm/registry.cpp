#include "algorithm/registry.hpp"

#include "errors/errors.hpp"
#include "modules/modules.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace slamfuse::algorithm {

namespace {
std::map<std::string, AlgorithmInfo>& table() {
    static std::map<std::string, AlgorithmInfo> algorithms; // built on first use: safe during static init
    return algorithms;
}

struct DeclaredModule {
    std::vector<std::string> names;
    bool loaded = false;
};
std::map<std::string, DeclaredModule>& declared() {
    static std::map<std::string, DeclaredModule> modules;
    return modules;
}

/// Registers what the module registered in its own copy of the registry (its code stays loaded).
void load(const std::string& name, DeclaredModule& module) {
    if (module.loaded) return;
    module.loaded = true;
    const AlgorithmModule* exported = nullptr;
    try {
        exported = &modules::get<AlgorithmModule>(name);
    } catch (const modules::ModuleError& e) {
        throw Failure(e.what());
    }
    for (const AlgorithmInfo* info : exported->algorithms())
        if (!table().count(info->name)) register_algorithm(*info);
    for (const std::string& algorithm : module.names)
        if (!table().count(algorithm))
            throw std::logic_error("module " + name + " does not register algorithm '" + algorithm + "'");
}

/// "integer in [1, 99]", "flag", "one of auto, rgbd".
std::string kind_of(const ParamSpec& p) {
    switch (p.type) {
    case ParamType::Integer:
    case ParamType::Number: {
        const bool bounded = p.range.min > -std::numeric_limits<double>::infinity() ||
                             p.range.max < std::numeric_limits<double>::infinity();
        return to_string(p.type) + (bounded ? " in " + p.range.to_string() : "") +
               (p.choices.empty() ? "" : " or " + p.choices.front());
    }
    case ParamType::Choice: {
        std::string out = "one of ";
        for (std::size_t i = 0; i < p.choices.size(); ++i)
            out += (i ? ", " : "") + p.choices[i];
        return out;
    }
    default:
        return to_string(p.type);
    }
}
} // namespace

bool register_algorithm(AlgorithmInfo info) {
    for (const ParamSpec& p : info.params) {
        try {
            check_value(p, p.default_value);
        } catch (const UsageError& e) {
            throw std::logic_error("algorithm '" + info.name + "': default of " + e.what());
        }
    }
    const std::string name = info.name;
    if (!table().emplace(name, std::move(info)).second)
        throw std::logic_error("algorithm '" + name + "' registered twice");
    return true;
}

bool declare_module(std::string module, std::vector<std::string> names) {
    for (const auto& [other, declared_module] : declared())
        for (const std::string& name : names)
            if (std::count(declared_module.names.begin(), declared_module.names.end(), name))
                throw std::logic_error("algorithm '" + name + "' declared by modules " + other + " and " +
                                       module);
    declared()[std::move(module)].names = std::move(names);
    return true;
}

std::vector<const AlgorithmInfo*> algorithms() {
    for (auto& [name, module] : declared())
        load(name, module);
    std::vector<const AlgorithmInfo*> all;
    for (const auto& [name, info] : table())
        all.push_back(&info);
    return all;
}

const AlgorithmInfo* find_algorithm(const std::string& name) {
    if (!table().count(name))
        for (auto& [module_name, module] : declared())
            if (std::count(module.names.begin(), module.names.end(), name)) load(module_name, module);
    const auto it = table().find(name);
    return it == table().end() ? nullptr : &it->second;
}

const AlgorithmInfo& require_algorithm(const std::string& name) {
    if (const AlgorithmInfo* info = find_algorithm(name)) return *info;
    std::string known; // without loading a module: each declared name and each registered one
    std::vector<std::string> names;
    for (const auto& [n, info] : table())
        names.push_back(n);
    for (const auto& [module_name, module] : declared())
        names.insert(names.end(), module.names.begin(), module.names.end());
    std::sort(names.begin(), names.end());
    names.erase(std::unique(names.begin(), names.end()), names.end());
    for (const std::string& n : names)
        known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown algorithm '" + name + "' (built in: " + known + "; see --list)");
}

std::unique_ptr<Algorithm> make_algorithm(const AlgorithmInfo& info, const ParamValues& given) {
    return info.make(resolve_params(info.params, given, info.name));
}

bool consumes(const AlgorithmInfo& info, stream::SensorKind kind) {
    return std::any_of(info.sensors.begin(), info.sensors.end(),
                       [&](const SensorNeed& need) { return need.kind == kind; });
}

std::string describe_text(const std::vector<const AlgorithmInfo*>& infos) {
    std::ostringstream out;
    for (const AlgorithmInfo* info : infos) {
        out << info->name << ": " << info->summary << "\n  sensors:";
        if (info->sensors.empty()) out << " none";
        out << "\n";
        for (const SensorNeed& need : info->sensors)
            out << "    " << stream::to_string(need.kind) << (need.required ? " (required)" : " (optional)")
                << ": " << need.help << "\n";
        out << "  parameters:" << (info->params.empty() ? " none" : "") << "\n";
        for (const ParamSpec& p : info->params)
            out << "    " << p.name << " = " << p.default_value << " (" << kind_of(p) << "): " << p.help
                << "\n";
    }
    return out.str();
}

std::string describe_json(const std::vector<const AlgorithmInfo*>& infos) {
    nlohmann::json all = nlohmann::json::array();
    for (const AlgorithmInfo* info : infos) {
        nlohmann::json sensors = nlohmann::json::array(), params = nlohmann::json::array();
        for (const SensorNeed& need : info->sensors)
            sensors.push_back(
                {{"kind", stream::to_string(need.kind)}, {"required", need.required}, {"help", need.help}});
        for (const ParamSpec& p : info->params) {
            nlohmann::json j{{"name", p.name},
                             {"type", to_string(p.type)},
                             {"default", p.default_value},
                             {"help", p.help}};
            if (p.type == ParamType::Integer || p.type == ParamType::Number) {
                if (!std::isinf(p.range.min))
                    j[p.range.min_open ? "exclusive_minimum" : "minimum"] = p.range.min;
                if (!std::isinf(p.range.max))
                    j[p.range.max_open ? "exclusive_maximum" : "maximum"] = p.range.max;
            }
            if (p.type == ParamType::Choice) j["choices"] = p.choices;
            if (p.type == ParamType::Number && !p.choices.empty()) j["or"] = p.choices; // "auto"
            params.push_back(std::move(j));
        }
        all.push_back(
            {{"name", info->name}, {"summary", info->summary}, {"sensors", sensors}, {"params", params}});
    }
    return all.dump(2) + "\n";
}

std::string describe_markdown(const std::vector<const AlgorithmInfo*>& infos) {
    std::ostringstream out;
    out << "# Built-in algorithms and their parameters\n\n"
           "Generated by `slam-run --list --list-format markdown` from each algorithm's parameter table "
           "(lib/algorithm/params.hpp); a test checks that this file is up to date.\n";
    for (const AlgorithmInfo* info : infos) {
        out << "\n## " << info->name << "\n\n" << info->summary << ".\n\nSensors:";
        if (info->sensors.empty()) out << " none.";
        out << "\n";
        for (const SensorNeed& need : info->sensors)
            out << "- " << stream::to_string(need.kind) << (need.required ? " (required)" : " (optional)")
                << ": " << need.help << "\n";
        if (info->params.empty()) {
            out << "\nNo parameters.\n";
            continue;
        }
        out << "\n| parameter | default | type | meaning |\n|---|---|---|---|\n";
        for (const ParamSpec& p : info->params)
            out << "| `" << p.name << "` | `" << p.default_value << "` | " << kind_of(p) << " | " << p.help
                << " |\n";
    }
    return out.str();
}

std::string describe_list(const std::vector<const AlgorithmInfo*>& infos, const std::string& format) {
    if (format == "text") return describe_text(infos);
    if (format == "json") return describe_json(infos);
    if (format == "markdown") return describe_markdown(infos);
    throw std::invalid_argument("unknown list format '" + format + "'");
}

} // namespace slamfuse::algorithm
