#include "run/params.hpp"

#include "cli/cli.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace slamfuse::run {

std::map<std::string, std::string> parse_assignments(const std::vector<std::string>& assignments) {
    std::map<std::string, std::string> values;
    for (const std::string& a : assignments) {
        const auto eq = a.find('=');
        if (eq == std::string::npos || eq == 0)
            throw cli::UsageError("--param '" + a + "': expected key=value");
        values[a.substr(0, eq)] = a.substr(eq + 1);
    }
    return values;
}

std::map<std::string, std::string> load_config(const std::string& path) {
    std::ifstream in(path);
    if (!in) throw cli::UsageError("cannot read config file '" + path + "'");
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
        throw cli::UsageError("config file '" + path + "' is not valid JSON: " + e.what());
    }
    if (!doc.is_object()) throw cli::UsageError("config file '" + path + "' must hold one JSON object");
    std::map<std::string, std::string> values;
    for (const auto& [key, value] : doc.items()) {
        if (value.is_string())
            values[key] = value.get<std::string>();
        else if (value.is_number() || value.is_boolean())
            values[key] = value.dump();
        else
            throw cli::UsageError("config file '" + path + "': '" + key +
                                  "' must be a string, number or bool");
    }
    return values;
}

Params resolve_params(const std::vector<ParamSpec>& specs, const std::map<std::string, std::string>& given,
                      const std::string& algorithm) {
    std::map<std::string, std::string> values;
    for (const ParamSpec& spec : specs)
        values[spec.name] = spec.default_value;
    for (const auto& [key, value] : given) {
        if (!values.contains(key)) {
            std::string declared;
            for (const ParamSpec& spec : specs)
                declared += (declared.empty() ? "" : ", ") + spec.name;
            throw cli::UsageError("algorithm '" + algorithm + "' has no parameter '" + key +
                                  "' (it has: " + (declared.empty() ? "none" : declared) + ")");
        }
        values[key] = value;
    }
    return Params(std::move(values));
}

const std::string& Params::text(const std::string& name) const {
    const auto it = values_.find(name);
    if (it == values_.end()) throw std::invalid_argument("undeclared parameter '" + name + "'");
    return it->second;
}

double Params::number(const std::string& name) const {
    const std::string& s = text(name);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(s.c_str(), &end);
    if (s.empty() || *end != '\0' || errno == ERANGE)
        throw cli::UsageError("parameter '" + name + "' = '" + s + "' is not a number");
    return v;
}

long long Params::integer(const std::string& name) const {
    const std::string& s = text(name);
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || *end != '\0' || errno == ERANGE)
        throw cli::UsageError("parameter '" + name + "' = '" + s + "' is not an integer");
    return v;
}

bool Params::flag(const std::string& name) const {
    const std::string& s = text(name);
    if (s == "true" || s == "1" || s == "yes") return true;
    if (s == "false" || s == "0" || s == "no") return false;
    throw cli::UsageError("parameter '" + name + "' = '" + s + "' is not true/false");
}

} // namespace slamfuse::run
