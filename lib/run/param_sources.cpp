#include "run/param_sources.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace slamfuse::run {

algorithm::ParamValues parse_assignments(const std::vector<std::string>& assignments) {
    algorithm::ParamValues values;
    for (const std::string& a : assignments) {
        const auto eq = a.find('=');
        if (eq == std::string::npos || eq == 0) throw UsageError("--param '" + a + "': expected key=value");
        values[a.substr(0, eq)] = a.substr(eq + 1);
    }
    return values;
}

algorithm::ParamValues load_config(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw UsageError("cannot read config file '" + path + "'");
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw UsageError("config file '" + path + "' is not valid JSON: " + e.what());
    }
    if (!doc.is_object()) throw UsageError("config file '" + path + "' must hold one JSON object");
    algorithm::ParamValues values;
    for (const auto& [key, value] : doc.items()) {
        if (value.is_string())
            values[key] = value.get<std::string>();
        else if (value.is_number() || value.is_boolean())
            values[key] = value.dump();
        else
            throw UsageError("config file '" + path + "': '" + key + "' must be a string, number or bool");
    }
    return values;
}

} // namespace slamfuse::run
