#pragma once
// Built-in algorithms by name. An algorithm's folder (lib/algorithms/...) registers itself with
// SLAMFUSE_REGISTER_ALGORITHM; a program that links `slam_algorithms` sees every one of them. A program
// may instead declare modules of algorithms (SLAMFUSE_ALGORITHM_MODULE: slamfuse-NAME.so, lib/modules),
// each loaded on the first use of one of its algorithms, or by algorithms() (every one, for --list).
#include "algorithm/algorithm.hpp"
#include "algorithm/params.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace slamfuse::algorithm {

struct AlgorithmInfo {
    std::string name;
    std::string summary;
    std::vector<SensorNeed> sensors;
    std::vector<ParamSpec> params;
    /// Makes an instance from values that resolve_params has checked against `params`.
    std::function<std::unique_ptr<Algorithm>(const ParamValues&)> make;
};

/// The info of an algorithm configured by a `Config` struct through its parameter table: `make` binds the
/// values into a Config (running the table's checks) and hands it to `build`.
template <class Config>
AlgorithmInfo describe(std::string name, std::string summary, std::vector<SensorNeed> sensors,
                       ParamTable<Config> table,
                       std::function<std::unique_ptr<Algorithm>(const Config&)> build) {
    std::vector<ParamSpec> specs = table.specs();
    return {std::move(name), std::move(summary), std::move(sensors), std::move(specs),
            [table = std::move(table), build = std::move(build)](const ParamValues& values) {
                return build(table.bind(values));
            }};
}

/// Adds an algorithm; a second one of the same name, or a default outside its own range, throws
/// std::logic_error (a programming error, found when the program starts).
bool register_algorithm(AlgorithmInfo info);
/// Declares that module `module` registers the algorithms `names`; find_algorithm loads it when asked
/// for one of them. Throws std::logic_error when a name is declared twice.
bool declare_module(std::string module, std::vector<std::string> names);
/// The table an algorithm module exports: every algorithm it registered (lib/algorithms/module.cpp).
struct AlgorithmModule {
    std::vector<const AlgorithmInfo*> (*algorithms)();
};

/// Every registered algorithm, sorted by name (after loading every declared module: Failure when one
/// cannot be loaded).
std::vector<const AlgorithmInfo*> algorithms();
/// The algorithm called `name` (loading its module first), or nullptr.
const AlgorithmInfo* find_algorithm(const std::string& name);
/// find_algorithm, or a UsageError naming the known ones.
const AlgorithmInfo& require_algorithm(const std::string& name);
/// Resolves `given` against the algorithm's table and makes an instance (UsageError on a bad value).
std::unique_ptr<Algorithm> make_algorithm(const AlgorithmInfo& info, const ParamValues& given);

/// Does the algorithm take records of this kind?
bool consumes(const AlgorithmInfo& info, stream::SensorKind kind);

/// What `--list` prints: each algorithm, its sensors and its parameters (type, range, default, help).
std::string describe_text(const std::vector<const AlgorithmInfo*>& infos);
/// The same as JSON (`--list --json`), and as Markdown tables (docs/algorithms.md is generated from it).
std::string describe_json(const std::vector<const AlgorithmInfo*>& infos);
std::string describe_markdown(const std::vector<const AlgorithmInfo*>& infos);
/// One of the three by name: "text", "json" or "markdown" (else std::invalid_argument).
std::string describe_list(const std::vector<const AlgorithmInfo*>& infos, const std::string& format);

} // namespace slamfuse::algorithm

#define SLAMFUSE_CONCAT_(a, b) a##b
#define SLAMFUSE_CONCAT(a, b) SLAMFUSE_CONCAT_(a, b)
/// At namespace scope in the algorithm's .cpp: SLAMFUSE_REGISTER_ALGORITHM(algorithm::describe(...));
/// At namespace scope: SLAMFUSE_ALGORITHM_MODULE("algorithms-kiss", {"kiss"}); (declare_module).
#define SLAMFUSE_ALGORITHM_MODULE(...)                                                                       \
    [[maybe_unused]] static const bool SLAMFUSE_CONCAT(slamfuse_module_, __LINE__) =                         \
        ::slamfuse::algorithm::declare_module(__VA_ARGS__)
#define SLAMFUSE_REGISTER_ALGORITHM(...)                                                                     \
    [[maybe_unused]] static const bool SLAMFUSE_CONCAT(slamfuse_registered_, __LINE__) =                     \
        ::slamfuse::algorithm::register_algorithm(__VA_ARGS__)
