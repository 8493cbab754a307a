// Timestamp parsing, association and batching, on hand-worked examples.
#include "datasets/common/calibration_yaml.hpp"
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

TEST_CASE("fuzzing regressions: stamps out of range or with trailing text are clear errors") {
    // fuzz_dataset_text: year 8986 in a KITTI timestamps.txt overflowed seconds * 10^9 (UBSan). int64 ns
    // since 1970 reach 2262-04-11.
    const std::string far = "8986-09-26 13:10:51.275615407";
    CHECK_THROWS_WITH_AS(parse_datetime_ns(far), ("'" + far + "' is out of range (years 1678-2262)").c_str(),
                         std::invalid_argument);
    const std::string path = test::temp_dir() + "/timestamps.txt";
    std::ofstream(path) << "2011-09-26 13:10:51.175862102\n" << far << "\n";
    CHECK_THROWS_WITH_AS(read_stamp_lines(path, parse_datetime_ns),
                         doctest::Contains((path + ":2: '").c_str()), DatasetError);
    // Found reading the parsers beside the target: text after the seconds, a signed fraction, a 13th
    // month were read as dates.
    for (const char* bad : {"2011-09-26 13:10:51abc", "2011-09-26 13:10:51.-5", "2011-13-26 13:10:51",
                            "2011-09-26 13:10:51.", "99999-09-26 13:10:51"})
        CHECK_THROWS_WITH_AS(parse_datetime_ns(bad), doctest::Contains("is not a date and time"),
                             std::invalid_argument);
    CHECK(parse_datetime_ns("2011-09-26 13:10:51") == 1317042651000000000);
    // Seconds go through lib/geometry's exact parser: whole * 10^9 overflowed, "1.-5" was 0.5 s and a
    // tenth digit hid any text after it. 1.0000000005 s = 1000000000.5 ns, rounded half up.
    for (const char* bad : {"99999999999999999.5", "1e300"})
        CHECK_THROWS_WITH_AS(parse_seconds_ns(bad),
                             ("number out of range: '" + std::string(bad) + "'").c_str(),
                             std::invalid_argument);
    for (const char* bad : {"1.-5", "1.1234567891x", "--1", ""})
        CHECK_THROWS_WITH_AS(parse_seconds_ns(bad), ("not a number: '" + std::string(bad) + "'").c_str(),
                             std::invalid_argument);
    CHECK(parse_seconds_ns("1.0000000005") == 1000000001);
    CHECK(parse_seconds_ns("-0.25") == -250000000);
}

TEST_CASE("fuzzing regressions: calibration files with huge values or alias bombs are clear errors") {
    const std::string dir = test::temp_dir();
    // fuzz_calibration: a resolution of 1e30 was cast to int for the message (UBSan: float-cast-overflow).
    const std::string cam = dir + "/sensor.yaml";
    std::ofstream(cam) << "rate_hz: 20\nT_BS:\n  data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]\n"
                          "resolution: [1e30, 480]\ncamera_model: pinhole\nintrinsics: [458, 457, 367, 248]\n"
                          "distortion_model: radial-tangential\ndistortion_coefficients: [0, 0, 0, 0]\n";
    CHECK_THROWS_WITH_AS(euroc_camera_sensor(cam, 0, "cam0", {752, 480}),
                         (cam + ": resolution 1e+30x480 does not match the images (752x480)").c_str(),
                         DatasetError);
    // Found reading the YAML reader beside the target: 8 lines of aliases, each naming the one before ten
    // times, are 10^8 numbers to flatten (the target timed out on it).
    const std::string bomb = dir + "/bomb.yaml";
    {
        std::ofstream out(bomb);
        out << "a0: &a0 [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
        for (int i = 1; i < 8; ++i) {
            out << "a" << i << ": &a" << i << " [";
            for (int k = 0; k < 10; ++k)
                out << (k ? ", " : "") << "*a" << i - 1;
            out << "]\n";
        }
        out << "rate_hz: 20\nT_BS:\n  data: *a7\n";
    }
    CHECK_THROWS_WITH_AS(euroc_imu_sensor(bomb, 2, "imu0"),
                         (bomb +
                          ": 'T_BS.data' has more than 4096 entries (aliases repeated?); not a calibration "
                          "list")
                             .c_str(),
                         DatasetError);
    // The same aliases within the limit are read: a1 is ten copies of a0, 100 numbers.
    CHECK(YamlFile(bomb).numbers("a1").size() == 100);
    // from_chars reads "nan" and "inf": numbers of text files must be finite.
    CHECK_THROWS_WITH_AS(parse_numbers({3, "1 nan 2"}, "calib.txt"), "calib.txt:3: 'nan' is not a number",
                         DatasetError);
    CHECK_THROWS_AS(parse_numbers({4, "inf"}, "calib.txt"), DatasetError);
}
