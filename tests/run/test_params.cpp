#include "cli/cli.hpp"
#include "run/params.hpp"
#include "run/registry.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

using namespace slamfuse;

TEST_CASE("parameters: key=value pairs, the last one of a key wins") {
    const auto v = run::parse_assignments({"a=1", "b=x=y", "a=2", "c="});
    CHECK(v.at("a") == "2");
    CHECK(v.at("b") == "x=y");
    CHECK(v.at("c") == "");
    CHECK_THROWS_AS(run::parse_assignments({"novalue"}), cli::UsageError);
    CHECK_THROWS_AS(run::parse_assignments({"=1"}), cli::UsageError);
}

TEST_CASE("parameters: a JSON config keeps strings, numbers and bools as text") {
    const std::string path = test::temp_dir() + "/cfg.json";
    const std::string text = R"({"name": "orb", "rate": 2.5, "on": true, "n": 7})";
    test::write_file(path, {reinterpret_cast<const std::byte*>(text.data()),
                            reinterpret_cast<const std::byte*>(text.data()) + text.size()});
    const auto v = run::load_config(path);
    CHECK(v.at("name") == "orb");
    CHECK(v.at("rate") == "2.5");
    CHECK(v.at("on") == "true");
    CHECK(v.at("n") == "7");
    CHECK_THROWS_AS(run::load_config(test::temp_dir() + "/missing.json"), cli::UsageError);
    const std::string bad = test::temp_dir() + "/bad.json";
    test::write_file(
        bad, {reinterpret_cast<const std::byte*>("[1]"), reinterpret_cast<const std::byte*>("[1]") + 3});
    CHECK_THROWS_AS(run::load_config(bad), cli::UsageError);
}

TEST_CASE("parameters: defaults, overrides, undeclared names and typed reads") {
    const std::vector<run::ParamSpec> specs{
        {"k", "3", "count"}, {"s", "0.5", "scale"}, {"f", "false", "flag"}};
    const run::Params p = run::resolve_params(specs, {{"s", "1.25"}, {"f", "yes"}}, "algo");
    CHECK(p.integer("k") == 3);
    CHECK(p.number("s") == 1.25);
    CHECK(p.flag("f"));
    CHECK_THROWS_WITH_AS(run::resolve_params(specs, {{"x", "1"}}, "algo"),
                         "algorithm 'algo' has no parameter 'x' (it has: k, s, f)", cli::UsageError);
    const run::Params q = run::resolve_params(specs, {{"k", "3.5"}, {"f", "maybe"}}, "algo");
    CHECK_THROWS_AS(q.integer("k"), cli::UsageError);
    CHECK_THROWS_AS(q.flag("f"), cli::UsageError);
    CHECK_THROWS_AS(q.text("undeclared"), std::invalid_argument);
}

TEST_CASE("registry: null and gt are built in, with their sensors and parameters") {
    const run::AlgorithmInfo* gt = run::find_algorithm("gt");
    REQUIRE(gt != nullptr);
    CHECK(run::consumes(*gt, stream::SensorKind::GroundTruth));
    CHECK_FALSE(run::consumes(*gt, stream::SensorKind::Camera));
    const run::AlgorithmInfo* null = run::find_algorithm("null");
    REQUIRE(null != nullptr);
    CHECK(run::consumes(*null, stream::SensorKind::Camera));
    CHECK(run::consumes(*null, stream::SensorKind::Lidar));
    CHECK_FALSE(run::consumes(*null, stream::SensorKind::GroundTruth)); // the baseline never sees the answer
    CHECK(run::find_algorithm("nope") == nullptr);
    CHECK_THROWS_AS(run::require_algorithm("nope"), cli::UsageError);
    const std::string list = run::describe_algorithms();
    CHECK(list.find("final = false") != std::string::npos);
    CHECK(list.find("ground-truth (required)") != std::string::npos);
    CHECK_THROWS_AS(run::register_algorithm({"gt", "again", {}, {}, {}}), std::logic_error);
}
