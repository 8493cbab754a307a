#pragma once
#include "run_output.hpp"
// Shared by the orb tests: converted streams (once per process), runs of orb, and what came out.
#include "stream/records.hpp"

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace slamfuse::test::orb {

/// `slam-convert ARGS > FILE` once per process (the same arguments give the same file).
const std::string& converted(const std::string& args);
/// slam-run orb PARAMS < in > out; returns out. Requires exit code 0.
std::string run_orb(const std::string& in, const std::string& params = "");
/// `in` through `slam-fuzz -c BASE.json` (the config written there) into BASE.slam; returns that path.
/// Requires exit code 0.
std::string fuzz_stream(const std::string& in, const std::string& config_json, const std::string& base);
/// slam-eval --json OPTIONS < run_output.
nlohmann::json evaluate(const std::string& run_output, const std::string& options = "");
double ate(const nlohmann::json& j);

/// Copies a stream, letting `edit` change each sensor description.
void rewrite_sensors(const std::string& in, const std::string& out,
                     const std::function<void(stream::SensorInfo&)>& edit);

} // namespace slamfuse::test::orb
