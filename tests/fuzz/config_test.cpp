#include "fuzz/catalogue.hpp"
#include "fuzz/config.hpp"
#include "fuzz/schema.hpp"
#include "fuzz/selection.hpp"
#include "support.hpp"

#include <doctest/doctest.h>

using namespace slamfuse;
using fuzz::ConfigError;
using fuzz::parse_config;

namespace {
/// The JSON path a bad config is rejected with.
std::string error_path(const std::string& json) {
    try {
        parse_config(json);
    } catch (const ConfigError& e) {
        return e.path();
    }
    return "(accepted)";
}
} // namespace

TEST_CASE("fuzz config: native format with every selector and parameter mode") {
    const auto c = parse_config(R"({"schema": "slamfuse.fuzz/1", "seed": 42, "rules": [
        {"name": "r", "sensors": ["cam0"], "kinds": "camera", "stereo": "independent",
         "frames": {"ids": [1, 5], "ranges": [[10, 20]], "times": [[1.5, 2.0]], "every": {"n": 4, "offset": 1},
                    "random_windows": {"duration_s": 1, "fraction": 0.1}},
         "perturb": [{"kind": "brightness", "delta": {"ramp": [0, 100]}},
                     {"kind": "blur", "k": {"per_frame": {"3": 5, "7": 9}, "default": 1}},
                     {"kind": "noise", "stddev": 8}]}]})");
    CHECK(c.seed == 42);
    REQUIRE(c.rules.size() == 1);
    const auto& r = c.rules[0];
    CHECK(r.stereo == fuzz::StereoMode::Independent);
    CHECK(r.frames.ids == std::vector<std::uint64_t>{1, 5});
    CHECK(r.frames.id_ranges[0].last == 20);
    CHECK(r.frames.time_ranges[0].start_s == 1.5);
    CHECK(*r.frames.every == 4);
    CHECK(*r.frames.every_offset == 1);
    CHECK(r.frames.random_windows->fraction == 0.1);
    REQUIRE(r.perturb.size() == 3);
    const auto& ramp = r.perturb[0].params.at("delta");
    CHECK(*ramp.at(0, 0.0) == 0);
    CHECK(*ramp.at(0, 0.25) == 25);
    CHECK(*ramp.at(0, 1.0) == 100);
    const auto& list = r.perturb[1].params.at("k");
    CHECK(*list.at(3, 0) == 5);
    CHECK(*list.at(7, 0) == 9);
    CHECK(*list.at(8, 0) == 1);
    CHECK(r.perturb[2].params.at("mean").value == 0); // default filled in
    CHECK(r.perturb[2].params.at("stddev").value == 8);
}

TEST_CASE("fuzz config: a file with \"frames\" and no \"rules\" is SLAMFuse's format") {
    const auto c = parse_config(R"({"frames": [{"id_range": [10, 20], "camera": ["blur", "brightness"],
        "sensor_settings": {"camera": {"kernel_size": 5, "brightness": 50}}}]})");
    CHECK(c.slamfuse_format);
    REQUIRE(c.rules.size() == 1);
    CHECK(c.rules[0].perturb[0].kind == "blur");
    CHECK(c.rules[0].perturb[0].params.at("k").value == 5);
    CHECK(c.rules[0].perturb[1].params.at("delta").value == 50);
    CHECK_FALSE(parse_config(R"({"rules": []})").slamfuse_format);
}

TEST_CASE("fuzz config: every mistake names its JSON path") {
    const std::string head = R"({"seed": 1, "rules": [{"kinds": "camera", )";
    CHECK(error_path(R"({"seed": 1, "rulez": []})") == "$.rulez");
    // A number beyond double's range (found by fuzz_config): nlohmann's out_of_range, not a parse_error.
    CHECK(error_path(R"({"seed": 1e99999, "rules": []})") == "$");
    CHECK(error_path(R"({"seed": 1, "rules": [})") == "$");
    CHECK(error_path(R"({"seed": -1, "rules": []})") == "$.seed");
    CHECK(error_path(R"({"schema": "slamfuse.fuzz/9", "rules": []})") == "$.schema");
    CHECK(error_path(head + R"("perturb": [{"kind": "blurr", "k": 3}]}]})") == "$.rules[0].perturb[0].kind");
    CHECK(error_path(head + R"("perturb": [{"kind": "blur", "k": 200}]}]})") == "$.rules[0].perturb[0].k");
    CHECK(error_path(head + R"("perturb": [{"kind": "blur", "k": 2.5}]}]})") == "$.rules[0].perturb[0].k");
    CHECK(error_path(head + R"("perturb": [{"kind": "blur", "k": "5"}]}]})") == "$.rules[0].perturb[0].k");
    CHECK(error_path(head + R"("perturb": [{"kind": "blur"}]}]})") == "$.rules[0].perturb[0]");
    CHECK(error_path(head + R"("perturb": [{"kind": "blur", "k": 3, "sigma": 1}]}]})") ==
          "$.rules[0].perturb[0].sigma");
    CHECK(error_path(head + R"("perturb": [{"kind": "brightness", "delta": {"ramp": [0, 300]}}]}]})") ==
          "$.rules[0].perturb[0].delta.ramp[1]");
    CHECK(error_path(head + R"("perturb": [{"kind": "brightness", "delta": {"per_frame": {"x": 3}}}]}]})") ==
          "$.rules[0].perturb[0].delta.per_frame.x");
    CHECK(error_path(head + R"("frames": {"ranges": [[5, 2]]}, "perturb": [{"kind": "blur", "k": 3}]}]})") ==
          "$.rules[0].frames.ranges[0]");
    CHECK(error_path(head + R"("frames": {"every": 0}, "perturb": [{"kind": "blur", "k": 3}]}]})") ==
          "$.rules[0].frames.every");
    CHECK(error_path(
              head +
              R"("frames": {"random_windows": {"fraction": 2}}, "perturb": [{"kind": "blur", "k": 3}]}]})") ==
          "$.rules[0].frames.random_windows.fraction");
    CHECK(error_path(head + R"("frames": {"idz": [1]}, "perturb": [{"kind": "blur", "k": 3}]}]})") ==
          "$.rules[0].frames.idz");
    CHECK(error_path(R"({"rules": [{"kinds": ["sonar"], "perturb": [{"kind": "drop"}]}]})") ==
          "$.rules[0].kinds[0]");
    CHECK(error_path(R"({"rules": [{"perturb": [{"kind": "drop"}]}]})") == "$.rules[0]");
    CHECK(error_path(R"({"frames": [{"id": 3, "camera": ["blur"], "sensor_settings": {"blur": 0}}]})") ==
          "$.frames[0].sensor_settings.blur");
    CHECK(error_path("{not json") == "$");
}

TEST_CASE("fuzz config: random windows are disjoint, inside the sequence, cover floor(f T / d) d, and follow "
          "the seed") {
    const fuzz::RandomWindows spec{1.0, 0.1};
    const double sequence_s = 95.0; // 9 windows of 1 s
    const auto a = fuzz::draw_windows(spec, sequence_s, 7);
    REQUIRE(a.size() == 9);
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(a[i].end_s - a[i].start_s == doctest::Approx(1.0));
        CHECK(a[i].start_s >= 0);
        CHECK(a[i].end_s <= sequence_s + 1e-9);
        if (i) CHECK(a[i].start_s >= a[i - 1].end_s - 1e-9);
    }
    const auto again = fuzz::draw_windows(spec, sequence_s, 7);
    const auto other = fuzz::draw_windows(spec, sequence_s, 8);
    CHECK(again[3].start_s == a[3].start_s);
    CHECK(other[3].start_s != a[3].start_s);
    CHECK(fuzz::draw_windows(spec, 5.4, 7).empty()); // 10% of 5.4 s holds no whole 1 s window
}

TEST_CASE("fuzz config: slam-fuzz rejects a bad config with exit 2, the path, and no output") {
    const std::string dir = test::temp_dir();
    test::sh("cat > " + dir +
             "/bad.json <<'EOF'\n{\"rules\": [{\"kinds\": \"camera\", \"perturb\": [{\"kind\": \"contrast\", "
             "\"c\": 300}]}]}\nEOF");
    const auto run = test::sh(test::bin("slam-fuzz") + " -c " + dir + "/bad.json < /dev/null");
    CHECK(run.exit_code == 2);
    CHECK(run.out.empty());
    CHECK(run.err.find("slam-fuzz: error: config $.rules[0].perturb[0].c: value 300 out of range") !=
          std::string::npos);
    const auto missing = test::sh(test::bin("slam-fuzz") + " -c " + dir + "/none.json < /dev/null");
    CHECK(missing.exit_code == 2);
}

TEST_CASE(
    "fuzz config: the JSON Schema in examples/ is the one slam-fuzz generates, with every perturbation") {
    const auto bytes =
        test::read_file(std::string(SLAMFUSE_SOURCE_DIR) + "/examples/fuzz-config.schema.json");
    const std::string stored(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    const std::string generated = fuzz::json_schema();
    CHECK(stored == generated); // regenerate with: slam-fuzz --schema > examples/fuzz-config.schema.json
    for (const auto& k : fuzz::catalogue())
        CHECK(generated.find("\"const\": \"" + k.name + "\"") != std::string::npos);
}
