#pragma once
// The config's JSON Schema (draft 2020-12), generated from the catalogue so that it never drifts.
#include <string>

namespace slamfuse::fuzz {

/// JSON Schema of schema slamfuse.fuzz/1 (native format, or SLAMFuse's), pretty-printed.
std::string json_schema();

} // namespace slamfuse::fuzz
