// SLAMFuse's own config format: the two real files from its image_filter branch, and hand-written variants.
#include "fuzz/config.hpp"
#include "support.hpp"

#include <algorithm>
#include <doctest/doctest.h>
#include <filesystem>
#include <optional>

using namespace slamfuse;
using fuzz::parse_config;

namespace {

/// One of SLAMFuse's example configs (image_filter branch, commit 4d93b6d), read in place beside
/// $SLAM_DATA's folder; none (with one message) when that folder is absent.
std::optional<fuzz::Config> upstream(const std::string& name) {
    const std::string dir = std::string(SLAMFUSE_SOURCE_DIR) + "/../shared/upstream/slamfuse-configs";
    if (!std::filesystem::exists(dir + "/" + name)) {
        MESSAGE("skipped: no SLAMFuse config " << name << " in " << dir);
        return std::nullopt;
    }
    return fuzz::load_config(dir + "/" + name);
}

std::string error_path(const std::string& json) {
    try {
        parse_config(json);
    } catch (const fuzz::ConfigError& e) {
        return e.path();
    }
    return "(accepted)";
}

std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges(const fuzz::Rule& r) {
    std::vector<std::pair<std::uint64_t, std::uint64_t>> out;
    for (const auto& ir : r.frames.id_ranges)
        out.emplace_back(ir.first, ir.last);
    return out;
}

std::vector<std::string> kinds(const fuzz::Rule& r) {
    std::vector<std::string> out;
    for (const auto& p : r.perturb)
        out.push_back(p.kind);
    return out;
}

double param(const fuzz::Rule& r, std::size_t i, const std::string& name) {
    return r.perturb.at(i).params.at(name).value;
}

bool warned(const fuzz::Config& c, const std::string& text) {
    return std::any_of(c.warnings.begin(), c.warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

} // namespace

TEST_CASE("fuzz slamfuse: SLAMFuse's enhance_config.json (top-level sensor_settings) is read as SLAMFuse "
          "reads it") {
    const auto read = upstream("enhance_config.json");
    if (!read) return;
    const fuzz::Config& c = *read;
    CHECK(c.slamfuse_format);
    REQUIRE(c.rules.size() == 3); // the fourth entry (id 1000) has pointcloud filters only
    CHECK(c.rules[0].kinds == std::vector<std::string>{"camera"});
    CHECK(ranges(c.rules[0]) == decltype(ranges(c.rules[0])){{0, 0}}); // SLAMFuse id 1 = our frame 0
    CHECK(kinds(c.rules[0]) == std::vector<std::string>{"blur", "slamfuse_noise"});
    CHECK(param(c.rules[0], 0, "k") == 5);
    CHECK(param(c.rules[0], 1, "mean") == 100);
    CHECK(param(c.rules[0], 1, "stddev") == 10);
    CHECK(ranges(c.rules[1]) == decltype(ranges(c.rules[1])){{1, 4}}); // id_range [2, 5], both ends
    CHECK(kinds(c.rules[1]) == std::vector<std::string>{"brightness"});
    CHECK(param(c.rules[1], 0, "delta") == 50);
    CHECK(ranges(c.rules[2]) == decltype(ranges(c.rules[2])){{99, 99}});
    CHECK(kinds(c.rules[2]) == std::vector<std::string>{"contrast"}); // "nothing" skipped
    CHECK(param(c.rules[2], 0, "c") == 100);
    REQUIRE(c.warnings.size() == 3); // one line per pointcloud filter, none for "nothing"
    CHECK(c.warnings[0].find("$.frames[1].pointcloud[0]: pointcloud filter \"color_distortion\"") == 0);
    CHECK(c.warnings[1].find("$.frames[1].pointcloud[1]: pointcloud filter \"resize\"") == 0);
    CHECK(c.warnings[2].find("$.frames[3].pointcloud[0]: pointcloud filter \"noise\"") == 0);
}

TEST_CASE(
    "fuzz slamfuse: SLAMFuse's enhance_config_new.json (settings per entry) is read as SLAMFuse reads it") {
    const auto read = upstream("enhance_config_new.json");
    if (!read) return;
    const fuzz::Config& c = *read;
    REQUIRE(c.rules.size() == 1);
    CHECK(ranges(c.rules[0]) == decltype(ranges(c.rules[0])){{0, 899}});
    CHECK(kinds(c.rules[0]) == std::vector<std::string>{"brightness"});
    CHECK(param(c.rules[0], 0, "delta") == 100);
    CHECK(c.warnings.empty());
}

TEST_CASE("fuzz slamfuse: settings per entry, else the top-level ones, and every absent field is 0") {
    const auto c = parse_config(R"({"frames": [
        {"id": 1, "camera": ["brightness", "contrast", "noise"]},
        {"id": 2, "camera": ["brightness", "noise"], "sensor_settings": {"camera": {"standard_deviation": 4}}},
        {"id": 3, "camera": ["brightness"], "sensor_settings": {"depth": {"brightness": 9}}}],
      "sensor_settings": {"camera": {"brightness": 30, "contrast": 20, "mean": 5, "standard_deviation": 7}}})");
    REQUIRE(c.rules.size() == 3);
    CHECK(param(c.rules[0], 0, "delta") == 30); // no settings of its own: the top-level ones
    CHECK(param(c.rules[0], 1, "c") == 20);
    CHECK(param(c.rules[0], 2, "mean") == 5);
    CHECK(param(c.rules[0], 2, "stddev") == 7);
    CHECK(param(c.rules[1], 0, "delta") == 0); // its own settings replace the top-level ones: absent = 0
    CHECK(param(c.rules[1], 1, "mean") == 0);
    CHECK(param(c.rules[1], 1, "stddev") == 4);
    CHECK(param(c.rules[2], 0, "delta") == 0); // settings without "camera": every camera field 0
    CHECK(c.warnings.empty());

    const auto none = parse_config(R"({"frames": [{"id": 4, "camera": ["contrast", "noise"]}]})");
    REQUIRE(none.rules.size() == 1);
    CHECK(param(none.rules[0], 0, "c") == 0); // F = 1: contrast 0 changes nothing, as in SLAMFuse
    CHECK(param(none.rules[0], 1, "stddev") == 0);
}

TEST_CASE("fuzz slamfuse: settings are held as SLAMFuse's FilterSettings holds them (float), and its "
          "\"value\" is read without a warning") {
    const auto c = parse_config(R"({"frames": [{"id": 1, "camera": ["brightness", "contrast", "noise"],
        "sensor_settings": {"camera": {"brightness": 0.1, "contrast": -37.3, "standard_deviation": 2.2,
                                       "value": 3}}}]})");
    REQUIRE(c.rules.size() == 1);
    CHECK(param(c.rules[0], 0, "delta") == static_cast<double>(0.1f)); // 0.100000001490116...
    CHECK(param(c.rules[0], 0, "delta") != 0.1);
    CHECK(param(c.rules[0], 1, "c") == static_cast<double>(-37.3f));
    CHECK(param(c.rules[0], 2, "stddev") == static_cast<double>(2.2f));
    CHECK(c.warnings.empty());
}

TEST_CASE("fuzz slamfuse: id vs id_range, ids from 1, \"nothing\" skipped silently") {
    const auto c = parse_config(R"({"seed": 9, "frames": [
        {"id": 7, "camera": ["nothing", "brightness"]},
        {"id_range": [10, 12], "camera": ["nothing"]},
        {"id": 20, "id_range": [30, 40], "camera": ["contrast"]}]})");
    CHECK(c.seed == 9);
    REQUIRE(c.rules.size() == 2); // an entry of "nothing" alone perturbs nothing
    CHECK(ranges(c.rules[0]) == decltype(ranges(c.rules[0])){{6, 6}});
    CHECK(kinds(c.rules[0]) == std::vector<std::string>{"brightness"});
    CHECK(ranges(c.rules[1]) == decltype(ranges(c.rules[1])){{19, 19}}); // SLAMFuse takes id over id_range
    REQUIRE(c.warnings.size() == 1);
    CHECK(c.warnings[0].find("$.frames[2].id_range: ignored") == 0);
    CHECK(error_path(R"({"frames": [{"id": 0, "camera": ["blur"]}]})") == "$.frames[0].id");
    CHECK(error_path(R"({"frames": [{"id_range": [0, 3], "camera": ["blur"]}]})") ==
          "$.frames[0].id_range[0]");
    CHECK(error_path(R"({"frames": [{"id_range": [5, 3], "camera": ["blur"]}]})") == "$.frames[0].id_range");
    CHECK(error_path(R"({"frames": [{"id": 2.5, "camera": ["blur"]}]})") == "$.frames[0].id");
}

TEST_CASE("fuzz slamfuse: overlapping entries: one entry per frame, the first listed wins, with a warning") {
    const auto c = parse_config(R"({"frames": [
        {"id_range": [1, 5], "camera": ["brightness"], "sensor_settings": {"camera": {"brightness": 10}}},
        {"id_range": [3, 7], "camera": ["brightness"], "sensor_settings": {"camera": {"brightness": 20}}},
        {"id": 4, "camera": ["contrast"]},
        {"id_range": [9, 9], "pointcloud": ["resize"]},
        {"id": 9, "camera": ["contrast"]}]})");
    REQUIRE(c.rules.size() == 2);
    CHECK(ranges(c.rules[0]) == decltype(ranges(c.rules[0])){{0, 4}});
    CHECK(ranges(c.rules[1]) == decltype(ranges(c.rules[1])){{5, 6}}); // SLAMFuse 6-7 only
    CHECK(param(c.rules[1], 0, "delta") == 20);
    CHECK(warned(c, "$.frames[1]: SLAMFuse frames 3-5 are also in $.frames[0], which comes first"));
    CHECK(warned(c, "$.frames[2]: SLAMFuse frames 4 are also in $.frames[0]"));
    CHECK(warned(c, "$.frames[2]: SLAMFuse frames 4 are also in $.frames[1]"));
    CHECK(warned(
        c,
        "$.frames[4]: SLAMFuse frames 9 are also in $.frames[3]")); // a pointcloud-only entry claims it too
}

TEST_CASE("fuzz slamfuse: pointcloud filters, unknown names and other sensors are warnings naming them") {
    const auto c = parse_config(R"({"frames": [
        {"id": 1, "camera": ["sharpen", "brightness"], "pointcloud": ["noise"], "depth": ["blur"]}],
      "comment": "x"})");
    REQUIRE(c.rules.size() == 1);
    CHECK(kinds(c.rules[0]) == std::vector<std::string>{"brightness"});
    REQUIRE(c.warnings.size() == 4);
    CHECK(warned(c, "$.comment: ignored"));
    CHECK(warned(c, "$.frames[0].camera[0]: SLAMFuse has no camera filter \"sharpen\""));
    CHECK(warned(c, "$.frames[0].pointcloud[0]: pointcloud filter \"noise\" is not implemented in SLAMFuse"));
    CHECK(warned(c, "$.frames[0].depth[0]: SLAMFuse filters only \"camera\" images; \"blur\" on \"depth\""));
    const auto typo = parse_config(R"({"frames": [{"id": 1, "camera": ["blur"],
        "sensor_settings": {"camera": {"kernel_size": 3, "kernal_size": 5}}}]})");
    CHECK(warned(typo, "$.frames[0].sensor_settings.camera.kernal_size: unknown setting, ignored"));
}

TEST_CASE("fuzz slamfuse: kernel_size 0 and other mistakes are refused with their JSON path") {
    // cv::blur asserts on a 0 x 0 box (SLAMFuse would abort), and kernel_size is 0 when absent.
    CHECK(error_path(R"({"frames": [{"id": 1, "camera": ["blur"]}]})") ==
          "$.frames[0].sensor_settings.camera.kernel_size");
    CHECK(
        error_path(
            R"({"frames": [{"id": 1, "camera": ["blur"]}], "sensor_settings": {"camera": {"kernel_size": 0}}})") ==
        "$.sensor_settings.camera.kernel_size");
    CHECK(
        error_path(
            R"({"frames": [{"id": 1, "camera": ["blur"], "sensor_settings": {"camera": {"kernel_size": 2.5}}}]})") ==
        "$.frames[0].sensor_settings.camera.kernel_size");
    CHECK(
        error_path(
            R"({"frames": [{"id": 1, "camera": ["contrast"], "sensor_settings": {"camera": {"contrast": 300}}}]})") ==
        "$.frames[0].sensor_settings.camera.contrast");
    CHECK(
        error_path(
            R"({"frames": [{"id": 1, "camera": ["noise"], "sensor_settings": {"camera": {"mean": "5"}}}]})") ==
        "$.frames[0].sensor_settings.camera.mean");
    CHECK(error_path(R"({"frames": [{"id": 1, "camera": "blur"}]})") == "$.frames[0].camera");
    CHECK(error_path(R"({"frames": [{"id": 1, "camera": [3]}]})") == "$.frames[0].camera[0]");
    CHECK(error_path(R"({"frames": {"id": 1}})") == "$.frames");
    // brightness beyond +-255 saturates every pixel either way: read as +-255
    const auto b = parse_config(R"({"frames": [{"id": 1, "camera": ["brightness"],
        "sensor_settings": {"camera": {"brightness": 400}}}]})");
    CHECK(param(b.rules[0], 0, "delta") == 255);
}

TEST_CASE("fuzz slamfuse: slam-fuzz prints each warning once on stderr, refuses kernel_size 0 with exit 2") {
    const std::string dir = test::temp_dir();
    REQUIRE(test::sh(test::bin("stream-fixture") + " make --frames 6 > " + dir + "/in.slf").exit_code == 0);
    test::sh("cat > " + dir +
             "/warn.json <<'EOF'\n{\"frames\": [{\"id_range\": [2, 3], \"camera\": [\"brightness\", "
             "\"sharpen\"], \"pointcloud\": [\"resize\"], \"sensor_settings\": {\"camera\": {\"brightness\": "
             "9}}}]}\nEOF");
    const auto run =
        test::sh(test::bin("slam-fuzz") + " --explain -c " + dir + "/warn.json < " + dir + "/in.slf");
    CHECK(run.exit_code == 0);
    CHECK(run.err ==
          "slam-fuzz: warning: config $.frames[0].camera[1]: SLAMFuse has no camera filter \"sharpen\"; "
          "skipped, as SLAMFuse skips it\n"
          "slam-fuzz: warning: config $.frames[0].pointcloud[0]: pointcloud filter \"resize\" is not "
          "implemented in SLAMFuse; skipped\n");
    CHECK(run.out.find("frame id n - 1 here") != std::string::npos);
    CHECK(run.out.find("cam0 (camera): 2 of 6 frames: 1-2") != std::string::npos);

    test::sh("cat > " + dir + "/zero.json <<'EOF'\n{\"frames\": [{\"id\": 1, \"camera\": [\"blur\"]}]}\nEOF");
    const auto zero = test::sh(test::bin("slam-fuzz") + " -c " + dir + "/zero.json < " + dir + "/in.slf");
    CHECK(zero.exit_code == 2);
    CHECK(zero.out.empty());
    CHECK(zero.err.find(
              "slam-fuzz: error: config $.frames[0].sensor_settings.camera.kernel_size: kernel_size is 0") ==
          0);
}
