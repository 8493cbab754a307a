// Timestamp parsing, association and batching, on hand-worked examples.
#include "datasets/common/frame_timing.hpp"
#include "datasets/common/stamps.hpp"
#include "datasets/common/text.hpp"
#include "datasets/common/yaml_file.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <fstream>

using namespace slamfuse;
using namespace slamfuse::datasets;

TEST_CASE("datasets: timestamps parse exactly") {
    CHECK(parse_seconds_ns("1341841873.405959") == 1341841873405959000);
    CHECK(parse_seconds_ns("0.5") == 500000000);
    CHECK(parse_seconds_ns("1.037359e-01") == 103735900);
    CHECK(parse_int_ns("1403715274312143104") == 1403715274312143104);
    // 2011-09-26 13:10:51 UTC = 1317042651 s (date -u -d '2011-09-26 13:10:51' +%s).
    CHECK(parse_datetime_ns("2011-09-26 13:10:51.174740992") == 1317042651174740992);
    CHECK_THROWS(parse_seconds_ns("12a.5"));
    CHECK_THROWS(parse_datetime_ns("yesterday"));
}

TEST_CASE("datasets: associate takes the closest pairs first, one to one, within the maximum") {
    // a: 0, 10, 20 ms; b: 4, 6, 30 ms; max 5 ms. Candidates: (0,4):4 (10,6):4 (10,4)? |10-4|=6 no; (20,?)
    // none except |20-30|=10 no. (0,6)? 6 no. So pairs (0,4), (10,6).
    const std::vector<std::int64_t> a{0, 10'000'000, 20'000'000}, b{4'000'000, 6'000'000, 30'000'000};
    const auto m = associate(a, b, 5'000'000);
    REQUIRE(m.size() == 2);
    CHECK(m[0] == std::pair<std::size_t, std::size_t>{0, 0});
    CHECK(m[1] == std::pair<std::size_t, std::size_t>{1, 1});
    // Greedy by difference: a=5 is 1 from b=6 and 1 from b=4; tie goes to the smaller b (sorted tuples):
    // (1,5,4) before (1,5,6); then a=7 takes b=6 (difference 1).
    const auto g = associate({5, 7}, {4, 6}, 3);
    REQUIRE(g.size() == 2);
    CHECK(g[0] == std::pair<std::size_t, std::size_t>{0, 0});
    CHECK(g[1] == std::pair<std::size_t, std::size_t>{1, 1});
    // With an offset of +10 the b stamps move onto the a stamps.
    CHECK(associate({20, 30}, {10, 20}, 1, 10).size() == 2);
}

TEST_CASE("datasets: samples are batched into the frames they precede") {
    // frames at 10, 20, 30; samples 5 10 | 15 20 | 25 | 35 36
    const auto b = batch_bounds({5, 10, 15, 20, 25, 35, 36}, {10, 20, 30});
    REQUIRE(b.size() == 5);
    CHECK(b == std::vector<std::size_t>{0, 2, 4, 5, 7});
    CHECK_THROWS_AS(require_increasing({1, 2, 2}, "x.txt"), DatasetError);
}

TEST_CASE("datasets: calibration YAML: EuRoC's %YAML:1.0 files, Kalibr's block matrices, errors") {
    const std::string path = test::temp_dir() + "/sensor.yaml";
    std::ofstream(path) << "%YAML:1.0\n# comment\nT_BS:\n  cols: 4\n  rows: 4\n  data: [1, 2, 3, 4,\n"
                           "    5, 6, 7, 8,\n    9, 10, 11, 12,\n    0, 0, 0, 1]\nrate_hz: 20 # Hz\n"
                           "intrinsics: [1.5, 2.5, 3.5, 4.5]\nname: cam0\n"
                           "cam1:\n  T_cam_imu:\n  - [1, 0, 0, 0.5]\n  - [0, 1, 0, 0]\n  - [0, 0, 1, 0]\n"
                           "  - [0, 0, 0, 1]\n";
    const YamlFile y(path);
    CHECK(y.numbers("T_BS.data").size() == 16);
    CHECK(y.numbers("T_BS.data")[11] == 12);
    CHECK(y.number("rate_hz") == 20);
    CHECK(y.numbers("intrinsics") == std::vector<double>{1.5, 2.5, 3.5, 4.5});
    CHECK(y.text("name") == "cam0");
    CHECK(y.has("cam1.T_cam_imu"));
    CHECK_FALSE(y.has("cam1.intrinsics"));
    const auto T = y.numbers("cam1.T_cam_imu");
    REQUIRE(T.size() == 16);
    CHECK(T[3] == 0.5);
    CHECK(T[15] == 1);
    CHECK_THROWS_WITH_AS(y.number("missing"), (path + ": no 'missing'").c_str(), DatasetError);
    CHECK_THROWS_WITH_AS(y.number("intrinsics"), (path + ": 'intrinsics' is not one number").c_str(),
                         DatasetError);
    CHECK_THROWS_WITH_AS(y.numbers("name"), (path + ": 'name' is not a list of numbers").c_str(),
                         DatasetError);
    CHECK_THROWS_WITH_AS(y.text("T_BS"), (path + ": 'T_BS' is not a single value").c_str(), DatasetError);
    const std::string bad = test::temp_dir() + "/bad.yaml";
    std::ofstream(bad) << "a: 1\nb: [1, 2\nc: 3\n";
    CHECK_THROWS_WITH_AS(YamlFile{bad}, doctest::Contains((bad + ":").c_str()), DatasetError);
    CHECK_THROWS_WITH_AS(YamlFile{bad}, doctest::Contains("YAML error"), DatasetError);
}
