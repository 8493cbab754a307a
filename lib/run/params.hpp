#pragma once
// Parameters from the command line (`--param key=value`) and a JSON config file, checked against an
// algorithm's declared parameters. Later sources win: defaults < config file < --param.
#include "run/algorithm.hpp"

#include <map>
#include <string>
#include <vector>

namespace slamfuse::run {

/// "key=value" pairs; throws cli::UsageError on a missing '=' or an empty key.
std::map<std::string, std::string> parse_assignments(const std::vector<std::string>& assignments);
/// A JSON object of key -> string, number or bool (numbers keep their JSON spelling). Throws UsageError.
std::map<std::string, std::string> load_config(const std::string& path);
/// Defaults overlaid with `given`; an undeclared name is a UsageError listing the declared ones.
Params resolve_params(const std::vector<ParamSpec>& specs, const std::map<std::string, std::string>& given,
                      const std::string& algorithm);

} // namespace slamfuse::run
