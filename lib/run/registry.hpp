#pragma once
// Built-in algorithms by name. An algorithm's folder (lib/algorithms/NAME/) registers itself with
// SLAMFUSE_REGISTER_ALGORITHM; tools that link `slam_algorithms` see every one of them.
#include "run/algorithm.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace slamfuse::run {

struct AlgorithmInfo {
    std::string name;
    std::string summary;
    std::vector<SensorNeed> sensors;
    std::vector<ParamSpec> params;
    std::function<std::unique_ptr<Algorithm>(const Params&)> make;
};

/// Adds an algorithm; a second one of the same name throws std::logic_error.
bool register_algorithm(AlgorithmInfo info);
/// Every registered algorithm, sorted by name.
std::vector<const AlgorithmInfo*> algorithms();
/// The algorithm called `name`, or nullptr.
const AlgorithmInfo* find_algorithm(const std::string& name);
/// find_algorithm, or a UsageError naming the known ones.
const AlgorithmInfo& require_algorithm(const std::string& name);
/// What `--list` prints: each algorithm, its sensors and its parameters with defaults and help.
std::string describe_algorithms();

/// Does the algorithm take records of this kind?
bool consumes(const AlgorithmInfo& info, stream::SensorKind kind);

} // namespace slamfuse::run

#define SLAMFUSE_CONCAT_(a, b) a##b
#define SLAMFUSE_CONCAT(a, b) SLAMFUSE_CONCAT_(a, b)
/// At namespace scope in the algorithm's .cpp: SLAMFUSE_REGISTER_ALGORITHM(AlgorithmInfo{...});
#define SLAMFUSE_REGISTER_ALGORITHM(...)                                                                     \
    [[maybe_unused]] static const bool SLAMFUSE_CONCAT(slamfuse_registered_, __LINE__) =                     \
        ::slamfuse::run::register_algorithm(__VA_ARGS__)
