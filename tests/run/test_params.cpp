#include "cli/cli.hpp"
#include "run/param_sources.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

using namespace slamfuse;

TEST_CASE("parameters: key=value pairs, the last one of a key wins") {
    const auto v = run::parse_assignments({"a=1", "b=x=y", "a=2", "c="});
    CHECK(v.at("a") == "2");
    CHECK(v.at("b") == "x=y");
    CHECK(v.at("c") == "");
    CHECK_THROWS_AS(run::parse_assignments({"novalue"}), UsageError);
    CHECK_THROWS_AS(run::parse_assignments({"=1"}), UsageError);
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
    CHECK_THROWS_AS(run::load_config(test::temp_dir() + "/missing.json"), UsageError);
    const std::string bad = test::temp_dir() + "/bad.json";
    test::write_file(
        bad, {reinterpret_cast<const std::byte*>("[1]"), reinterpret_cast<const std::byte*>("[1]") + 3});
    CHECK_THROWS_AS(run::load_config(bad), UsageError);
}
