#pragma once
// Every perturbation slam-fuzz knows: its name, the sensor data it applies to, its parameters with
// defaults and allowed ranges. The config parser validates against this table; --explain prints from it.
#include <optional>
#include <string>
#include <vector>

namespace slamfuse::fuzz {

/// What a perturbation acts on. Stream perturbations act on records of any sensor.
enum class Family { Camera, Depth, Lidar, Imu, Stream };
std::string to_string(Family family);

struct ParamSpec {
    std::string name;
    std::optional<double> fallback; // default when the config leaves it out; none = required
    double min, max;
    bool integer = false;
    std::string help;
};

struct KindSpec {
    std::string name;
    Family family;
    std::vector<ParamSpec> params;
    std::string help;
};

const std::vector<KindSpec>& catalogue();
/// The spec of `name`, or nullptr.
const KindSpec* find_kind(const std::string& name);

} // namespace slamfuse::fuzz
