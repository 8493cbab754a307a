// The typed parameter table: defaults read from the config struct, text values checked by type and range,
// bound into the struct, and described for --list. Expected texts and values are written out by hand.
#include "algorithm/registry.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

using namespace slamfuse;
using algorithm::ParamTable;

namespace {

enum class Shape { Round, Square };

struct Inner {
    double gain = 0.25;
};

struct Sample {
    int count = 3;
    double scale = 0.1;
    bool on = false;
    Shape shape = Shape::Square;
    std::string label = "x";
    std::optional<double> tilt;
    Inner inner;
};

ParamTable<Sample> sample_table() {
    return ParamTable<Sample>()
        .integer("count", &Sample::count, algorithm::between(1, 10), "how many")
        .number("scale", &Sample::scale, algorithm::above(0), "how big")
        .flag("on", &Sample::on, "whether")
        .choice(
            "shape", &Sample::shape,
            std::vector<std::pair<std::string, Shape>>{{"round", Shape::Round}, {"square", Shape::Square}},
            "which")
        .text("label", &Sample::label, "what")
        .number_or_auto("tilt", &Sample::tilt, algorithm::between(-5, 5), "degrees")
        .number("gain", algorithm::field(&Sample::inner, &Inner::gain), algorithm::above_up_to(0, 1), "inner")
        .check([](const Sample& s) {
            if (s.count > 5 && s.on) throw UsageError("sample: count > 5 needs on=false");
        });
}

} // namespace

TEST_CASE("parameter table: defaults come from the struct, spelled as values travel") {
    const auto specs = sample_table().specs();
    REQUIRE(specs.size() == 7);
    CHECK(specs[0].default_value == "3");
    CHECK(specs[1].default_value == "0.1"); // shortest text that reads back to 0.1
    CHECK(specs[2].default_value == "false");
    CHECK(specs[3].default_value == "square");
    CHECK(specs[4].default_value == "x");
    CHECK(specs[5].default_value == "auto");
    CHECK(specs[6].default_value == "0.25");
    CHECK(specs[3].choices == std::vector<std::string>{"round", "square"});
    CHECK(algorithm::format_number(100.0) == "100");
    CHECK(algorithm::format_number(0.002) == "0.002");
    CHECK(algorithm::format_number(1.2) == "1.2");
}

TEST_CASE("parameter table: values are checked by type and range, then bound") {
    const auto table = sample_table();
    const auto& specs = table.specs();
    const Sample d = table.bind(algorithm::resolve_params(specs, {}, "sample"));
    CHECK(d.count == 3);
    CHECK(d.scale == 0.1);
    CHECK(!d.on);
    CHECK(d.shape == Shape::Square);
    CHECK(!d.tilt);
    CHECK(d.inner.gain == 0.25);

    const Sample s = table.bind(algorithm::resolve_params(specs,
                                                          {{"count", "5"},
                                                           {"scale", "2.5"},
                                                           {"on", "yes"},
                                                           {"shape", "round"},
                                                           {"label", "a b"},
                                                           {"tilt", "-0.5"},
                                                           {"gain", "1"}},
                                                          "sample"));
    CHECK(s.count == 5);
    CHECK(s.scale == 2.5);
    CHECK(s.on);
    CHECK(s.shape == Shape::Round);
    CHECK(s.label == "a b");
    REQUIRE(s.tilt);
    CHECK(*s.tilt == -0.5);
    CHECK(s.inner.gain == 1.0);

    const auto refused = [&](const algorithm::ParamValues& given) {
        try {
            algorithm::resolve_params(specs, given, "sample");
        } catch (const UsageError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    CHECK(refused({{"count", "0"}}) == "sample: parameter count = '0' is out of range [1, 10]");
    CHECK(refused({{"count", "11"}}) == "sample: parameter count = '11' is out of range [1, 10]");
    CHECK(refused({{"count", "2.5"}}) == "sample: parameter count = '2.5' is not an integer");
    CHECK(refused({{"scale", "0"}}) == "sample: parameter scale = '0' is out of range (0, inf)");
    CHECK(refused({{"scale", "abc"}}) == "sample: parameter scale = 'abc' is not a number");
    CHECK(refused({{"scale", "nan"}}) == "sample: parameter scale = 'nan' is not a number");
    CHECK(refused({{"on", "maybe"}}) == "sample: parameter on = 'maybe' is not true/false");
    CHECK(refused({{"shape", "oval"}}) == "sample: parameter shape = 'oval' is not one of round, square");
    CHECK(refused({{"tilt", "6"}}) == "sample: parameter tilt = '6' is out of range [-5, 5]");
    CHECK(refused({{"gain", "0"}}) == "sample: parameter gain = '0' is out of range (0, 1]");
    CHECK(refused({{"nope", "1"}}) ==
          "algorithm 'sample' has no parameter 'nope' (it has: count, scale, on, shape, label, tilt, gain)");
    CHECK(refused({{"tilt", "auto"}, {"count", "5"}}) == "accepted");
    // A rule over several fields runs when binding.
    CHECK_THROWS_WITH_AS(
        table.bind(algorithm::resolve_params(specs, {{"count", "6"}, {"on", "true"}}, "sample")),
        "sample: count > 5 needs on=false", UsageError);
}

TEST_CASE("registry: an algorithm is described once, in text, JSON and Markdown") {
    struct Tiny final : algorithm::Algorithm {
        void init(const std::map<std::uint16_t, stream::SensorInfo>&) override {}
        algorithm::Output process(const stream::Record&) override { return {}; }
    };
    const algorithm::AlgorithmInfo info =
        algorithm::describe<Sample>("tiny", "a test", {{stream::SensorKind::Imu, false, "an IMU"}},
                                    sample_table(), [](const Sample&) { return std::make_unique<Tiny>(); });
    const std::string text = algorithm::describe_text({&info});
    CHECK(text.find("    count = 3 (integer in [1, 10]): how many\n") != std::string::npos);
    CHECK(text.find("    tilt = auto (number in [-5, 5] or auto): degrees\n") != std::string::npos);
    CHECK(text.find("    shape = square (one of round, square): which\n") != std::string::npos);
    CHECK(text.find("    imu (optional): an IMU\n") != std::string::npos);
    const auto json = nlohmann::json::parse(algorithm::describe_json({&info}));
    CHECK(json[0]["name"] == "tiny");
    CHECK(json[0]["params"][0]["minimum"] == 1);
    CHECK(json[0]["params"][0]["maximum"] == 10);
    CHECK(json[0]["params"][1]["exclusive_minimum"] == 0);
    CHECK_FALSE(json[0]["params"][1].contains("maximum"));
    CHECK(json[0]["params"][3]["choices"] == nlohmann::json({"round", "square"}));
    CHECK(algorithm::describe_markdown({&info}).find("| `scale` | `0.1` | number in (0, inf) | how big |") !=
          std::string::npos);
    CHECK(info.make(algorithm::resolve_params(info.params, {{"count", "4"}}, "tiny")) != nullptr);
}

TEST_CASE("registry: a default outside its own range, or a second algorithm of a name, is refused") {
    struct Bad {
        int n = 0;
    };
    CHECK_THROWS_AS(
        algorithm::register_algorithm(algorithm::describe<Bad>(
            "bad-default", "", {}, ParamTable<Bad>().integer("n", &Bad::n, algorithm::at_least(1), ""),
            [](const Bad&) -> std::unique_ptr<algorithm::Algorithm> { return nullptr; })),
        std::logic_error);
    CHECK(algorithm::find_algorithm("bad-default") == nullptr);
    CHECK_THROWS_AS(algorithm::register_algorithm({"gt", "again", {}, {}, {}}), std::logic_error);
}

TEST_CASE("registry: every built-in algorithm is made from its defaults, and refuses an unknown name") {
    const auto all = algorithm::algorithms();
    CHECK(all.size() >= 2);
    for (const algorithm::AlgorithmInfo* info : all) {
        CAPTURE(info->name);
        CHECK(algorithm::make_algorithm(*info, {}) != nullptr);
        CHECK_THROWS_AS(algorithm::make_algorithm(*info, {{"no_such_parameter", "1"}}), UsageError);
    }
}

TEST_CASE("registry: null and gt are built in, with their sensors and parameters") {
    const algorithm::AlgorithmInfo* gt = algorithm::find_algorithm("gt");
    REQUIRE(gt != nullptr);
    CHECK(algorithm::consumes(*gt, stream::SensorKind::GroundTruth));
    CHECK_FALSE(algorithm::consumes(*gt, stream::SensorKind::Camera));
    const algorithm::AlgorithmInfo* null = algorithm::find_algorithm("null");
    REQUIRE(null != nullptr);
    CHECK(algorithm::consumes(*null, stream::SensorKind::Camera));
    CHECK(algorithm::consumes(*null, stream::SensorKind::Lidar));
    CHECK_FALSE(
        algorithm::consumes(*null, stream::SensorKind::GroundTruth)); // the baseline never sees the answer
    CHECK(algorithm::find_algorithm("nope") == nullptr);
    CHECK_THROWS_AS(algorithm::require_algorithm("nope"), UsageError);
    const std::string list = algorithm::describe_text(algorithm::algorithms());
    CHECK(list.find("final = false (flag)") != std::string::npos);
    CHECK(list.find("ground-truth (required)") != std::string::npos);
}
