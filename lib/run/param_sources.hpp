#pragma once
// Where parameter values come from: the command line (`--param key=value`) and a JSON config file. Later
// sources win: defaults < config file < --param (algorithm::resolve_params checks them).
#include "algorithm/params.hpp"

#include <string>
#include <vector>

namespace slamfuse::run {

/// "key=value" pairs; throws UsageError on a missing '=' or an empty key.
algorithm::ParamValues parse_assignments(const std::vector<std::string>& assignments);
/// A JSON object of key -> string, number or bool (numbers keep their JSON spelling). Throws UsageError.
algorithm::ParamValues load_config(const std::string& path);

} // namespace slamfuse::run
