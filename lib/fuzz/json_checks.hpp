#pragma once
// Checks shared by the config parsers: each failure is a ConfigError naming the JSON path.
#include "fuzz/catalogue.hpp"
#include "fuzz/config.hpp"

#include <nlohmann/json_fwd.hpp>
#include <string>

namespace slamfuse::fuzz {

/// "a number", "an object", ... for messages.
std::string type_of(const nlohmann::json& j);
[[noreturn]] void fail(const std::string& path, const std::string& message);
/// `v` inside the spec's range (and an integer where the spec says so), else a ConfigError at `path`.
double in_range(const ParamSpec& spec, double v, const std::string& path);

} // namespace slamfuse::fuzz
