// Trajectory readers and writers: formats, exact stamps, checks with file and line, round trips, and the
// parser's edge cases (exponents, CRLF, comments, trailing blanks).
#include "geometry/trajectory_io.hpp"
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <sstream>

using namespace slamfuse;
using namespace slamfuse::geometry;

namespace {

std::string error_of(const std::string& text, const ReadOptions& o = {}) {
    try {
        parse_trajectory(text, "t.txt", o);
    } catch (const TrajectoryError& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST_CASE("exact decimal stamps") {
    CHECK(parse_scaled_1e9("1.706282470098386526e+09") == 1706282470098386526);
    CHECK(parse_scaled_1e9("1311868164.363181") == 1311868164363181000);
    CHECK(parse_scaled_1e9("0.5") == 500000000);
    CHECK(parse_scaled_1e9("1.0373590e-01") == 103735900);
    CHECK(parse_scaled_1e9("+2") == 2000000000);
    CHECK(parse_scaled_1e9("-1.5e-9") == -2);
    CHECK(parse_scaled_1e9("0.0000000014") == 1);
    CHECK_THROWS_AS(parse_scaled_1e9("1403715524907143168"), std::invalid_argument); // 1.4e27: too big
    CHECK_THROWS_AS(parse_scaled_1e9("12a"), std::invalid_argument);
    CHECK(parse_scaled_1e9("0e999999999") == 0); // no billion-step loop
    CHECK(parse_scaled_1e9("5e-999999999") == 0);
    CHECK_THROWS_AS(parse_scaled_1e9("1e999999999"), std::invalid_argument);
    CHECK_THROWS_AS(parse_scaled_1e9(""), std::invalid_argument);
    CHECK(format_seconds(1706282470098386526) == "1706282470.098386526");
    CHECK(format_seconds(-1500000000) == "-1.500000000");
    CHECK(format_seconds(5) == "0.000000005");
}

TEST_CASE("format detection") {
    CHECK(detect_format("# c\n\n1 0 0 0 0 0 0 1\n", "x") == TrajectoryFormat::Tum);
    CHECK(detect_format("1 0 0 0 0 1 0 0 0 0 1 0\n", "x") == TrajectoryFormat::Kitti);
    CHECK(detect_format("#timestamp,x\n1403715524907143168,0,0,0,1,0,0,0\n", "x") == TrajectoryFormat::Euroc);
    CHECK_THROWS_WITH_AS(detect_format("#\n1 2 3\n", "x"),
                         doctest::Contains("x:2: cannot detect the format: 3 columns"), TrajectoryError);
    CHECK_THROWS_WITH_AS(detect_format("# only comments\n", "x"), "x: no poses in the file", TrajectoryError);
}

TEST_CASE("TUM in seconds and in nanoseconds") {
    const Trajectory s = parse_trajectory("1.5 1 2 3 0 0 0 1\n2.25 4 5 6 0 0 1 0\n", "a");
    REQUIRE(s.size() == 2);
    CHECK(s.stamps_ns == std::vector<std::int64_t>{1500000000, 2250000000});
    CHECK(s.poses[1].translation().isApprox(Eigen::Vector3d(4, 5, 6)));
    // qz = 1: 180 degrees about z.
    CHECK(s.poses[1].linear().isApprox(Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()));
    const Trajectory n =
        parse_trajectory("1403715524907143168 0 0 0 0 0 0 1\n1403715524912143104 0 0 0 0 0 0 1\n", "b");
    CHECK(n.stamps_ns == std::vector<std::int64_t>{1403715524907143168, 1403715524912143104});
    CHECK(n.lines == std::vector<std::size_t>{1, 2});
}

TEST_CASE("EuRoC CSV: ns stamps, quaternion w first, extra columns ignored") {
    const Trajectory e =
        parse_trajectory("#timestamp, p_x, ...\n1403715524907143168, 1, 2, 3, 0, 0, 0, 1, 9, 9\n", "e");
    REQUIRE(e.size() == 1);
    CHECK(e.stamps_ns[0] == 1403715524907143168);
    CHECK(e.poses[0].linear().isApprox(Eigen::Vector3d(-1, -1, 1).asDiagonal().toDenseMatrix()));
}

TEST_CASE("the real files read with their sizes") {
    test::require_data({"tum/rgbd_dataset_freiburg2_desk", "kitti/odometry/dataset", "euroc/V1_02_medium"});
    const std::string d = test::data_dir();
    std::vector<std::string> warnings;
    ReadOptions o;
    o.warnings = &warnings;
    CHECK(read_trajectory(d + "/tum/rgbd_dataset_freiburg2_desk/groundtruth.txt", o).size() ==
          20956); // 1 duplicate
    REQUIRE(warnings.size() == 1);
    CHECK(warnings[0].find("groundtruth.txt:10863: duplicate timestamp") != std::string::npos);
    const Trajectory k = read_trajectory(d + "/kitti/odometry/dataset/poses/00.txt");
    CHECK(k.size() == 4541);
    CHECK_FALSE(k.has_stamps());
    o.times_path = d + "/kitti/odometry/dataset/sequences/00/times.txt";
    const Trajectory kt = read_trajectory(d + "/kitti/odometry/dataset/poses/00.txt", o);
    CHECK(kt.stamps_ns[1] == 103735900);
    const Trajectory v = read_trajectory(d + "/euroc/V1_02_medium/mav0/state_groundtruth_estimate0/data.csv");
    CHECK(v.size() == 16702);
    CHECK(v.stamps_ns[0] == 1403715524907143168);
}

TEST_CASE("bad input names the file and line") {
    CHECK(error_of("1 0 0 0 0 0 0 1\n2 0 0 x 0 0 0 1\n") == "t.txt:2: not a number: 'x'");
    CHECK(error_of("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 1\n") == "t.txt:2: expected 8 tum columns, got 7");
    CHECK(error_of("2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n") ==
          "t.txt:2: timestamp earlier than on line 1 (unsorted)");
    CHECK(error_of("1 0 0 0 0 0 0 2\n").find("t.txt:1: quaternion norm 2") == 0);
    CHECK(error_of("1 0 0 0 0 0 0 0\n").find("t.txt:1: quaternion norm 0") == 0);
    CHECK(error_of("1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0 0 2 0 0 0 0 1 0\n")
              .find("t.txt:2: the 3x3 part is not a rotation") == 0);
    CHECK(error_of("") == "t.txt: no poses in the file");
    CHECK_THROWS_WITH_AS(read_trajectory("/nonexistent/x.txt"), "/nonexistent/x.txt: cannot open",
                         TrajectoryError);
}

TEST_CASE("fuzzing regressions: huge exponents and overflowing rotations are clear errors") {
    // fuzz_trajectory: an exponent near INT_MAX overflowed the decimal parser's int (UBSan: signed
    // overflow); it is out of range, and one near INT_MIN is 0.
    CHECK(error_of("1e2147483647 0 0 0 0 0 0 1\n") ==
          "t.txt:1: timestamp: number out of range: '1e2147483647'");
    CHECK_THROWS_WITH_AS(parse_scaled_1e9("1e2147483647"), "number out of range: '1e2147483647'",
                         std::invalid_argument);
    CHECK(parse_scaled_1e9("5e-2147483648") == 0);
    // KITTI entries of 1e200 make R^T R overflow into inf - inf = NaN, which passed "orth > 1e-2".
    CHECK(error_of("1e200 1e200 0 0 1e200 -1e200 0 0 0 0 1 0\n")
              .find("t.txt:1: the 3x3 part is not a rotation") == 0);
}

TEST_CASE("documented fix-ups: duplicates dropped, slightly non-unit quaternions normalised") {
    std::vector<std::string> warnings;
    ReadOptions o;
    o.warnings = &warnings;
    const Trajectory t = parse_trajectory("1 0 0 0 0 0 0 1\n1 5 5 5 0 0 0 1\n2 0 0 0 0 0 0 1.05\n", "w", o);
    REQUIRE(t.size() == 2);
    CHECK(t.poses[0].translation().norm() == 0); // the first pose at a stamp counts
    CHECK(t.poses[1].linear().isApprox(Eigen::Matrix3d::Identity()));
    REQUIRE(warnings.size() == 2);
    CHECK(warnings[0] == "w:2: duplicate timestamp (same as line 1): pose dropped");
    CHECK(warnings[1].find("w:3: quaternion norm 1.05") == 0);
}

TEST_CASE("writers read back exactly") {
    Trajectory t;
    t.stamps_ns = {1706282470098386526, 1706282470198386527};
    t.poses = {
        make_pose({458074.60429336299, 5429380.1720932722, 162.9059191997379},
                  Eigen::Quaterniond(0.76751020522012914, -0.0050406222547191726, 0.00040553696112186099,
                                     -0.64101678024059072)),
        make_pose({1e-300, -2.5, 3}, Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX())))};
    for (TrajectoryFormat f : {TrajectoryFormat::Tum, TrajectoryFormat::Euroc, TrajectoryFormat::Kitti}) {
        INFO(to_string(f));
        std::ostringstream out, times;
        if (f == TrajectoryFormat::Tum) write_tum(out, t);
        if (f == TrajectoryFormat::Euroc) write_euroc(out, t);
        if (f == TrajectoryFormat::Kitti) write_kitti(out, t, &times);
        const Trajectory back = parse_trajectory(out.str(), "rt");
        CHECK(detect_format(out.str(), "rt") == f);
        REQUIRE(back.size() == 2);
        if (f == TrajectoryFormat::Kitti) {
            CHECK(times.str() == "1706282470.098386526\n1706282470.198386527\n");
            for (int i = 0; i < 2; ++i)
                CHECK(back.poses[i].matrix() == t.poses[i].matrix()); // bit for bit
        } else {
            CHECK(back.stamps_ns == t.stamps_ns);
            for (int i = 0; i < 2; ++i) {
                CHECK(back.poses[i].translation() == t.poses[i].translation());
                CHECK(back.poses[i].linear().isApprox(t.poses[i].linear(), 1e-15));
            }
        }
    }
    const std::string dir = test::temp_dir();
    write_trajectory(dir + "/k.txt", t, TrajectoryFormat::Kitti, dir + "/times.txt");
    ReadOptions o;
    o.times_path = dir + "/times.txt";
    CHECK(read_trajectory(dir + "/k.txt", o).stamps_ns == t.stamps_ns);
    Trajectory no_time = t;
    no_time.stamps_ns.clear();
    std::ostringstream sink;
    CHECK_THROWS_WITH_AS(write_tum(sink, no_time), "TUM needs timestamps; the trajectory has none",
                         TrajectoryError);
}

TEST_CASE("KITTI times files are checked against the poses") {
    const std::string dir = test::temp_dir();
    std::ofstream(dir + "/k.txt") << "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 1 0 1 0 0 0 0 1 0\n";
    std::ofstream(dir + "/t1.txt") << "0.0\n";
    std::ofstream(dir + "/t2.txt") << "0.1\n0.1\n";
    ReadOptions o;
    o.times_path = dir + "/t1.txt";
    CHECK_THROWS_WITH_AS(read_trajectory(dir + "/k.txt", o), doctest::Contains("t1.txt: 1 times for 2 poses"),
                         TrajectoryError);
    o.times_path = dir + "/t2.txt";
    CHECK_THROWS_WITH_AS(read_trajectory(dir + "/k.txt", o),
                         doctest::Contains("t2.txt:2: time not after the previous one"), TrajectoryError);
}

// Edge cases of the text parser, the expected values written out by hand from the text.
TEST_CASE("TUM: exponents, signs, CRLF, comments, blank lines, trailing blanks") {
    const std::string text = "# timestamp tx ty tz qx qy qz qw\r\n"
                             "\r\n"
                             "1.5e0 1e-3 -2.5E+1 +3 0 0 0 1 \t\r\n"
                             "   # an indented comment\r\n"
                             " \t \r\n"
                             "\t2.000000001 0.5 0 0 0 0 0.7071067811865476 0.7071067811865476\r\n";
    const Trajectory t = parse_trajectory(text, "t.txt");
    REQUIRE(t.size() == 2);
    CHECK(t.stamps_ns == std::vector<std::int64_t>{1'500'000'000, 2'000'000'001});
    CHECK(t.lines == std::vector<std::size_t>{3, 6});
    CHECK(t.poses[0].translation().x() == 0.001);
    CHECK(t.poses[0].translation().y() == -25.0);
    CHECK(t.poses[0].translation().z() == 3.0);
    CHECK(t.poses[0].linear().isApprox(Eigen::Matrix3d::Identity()));
    // qz = qw = sqrt(1/2): 90 degrees about z, x -> y.
    CHECK(t.poses[1].translation().x() == 0.5);
    CHECK(t.poses[1].linear()(1, 0) == doctest::Approx(1.0).epsilon(1e-12));
    CHECK(t.poses[1].linear()(0, 1) == doctest::Approx(-1.0).epsilon(1e-12));
    CHECK(t.poses[1].linear()(0, 0) == doctest::Approx(0.0).epsilon(1e-12));
}

TEST_CASE("a stamp with an exponent is exact; a file without a final line end reads its last line") {
    const Trajectory t = parse_trajectory("1.7e9 0 0 0 0 0 0 1\n1.700000000000000001E+9 1 0 0 0 0 0 1", "t");
    CHECK(t.stamps_ns == std::vector<std::int64_t>{1'700'000'000'000'000'000, 1'700'000'000'000'000'001});
}

TEST_CASE("KITTI: exponents and CRLF") {
    const Trajectory t = parse_trajectory("1 0 0 1e1 0 1 0 -2.5e-1 0 0 1 3E0\r\n"
                                          "1.0 0.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 0.0 1.0 0.0 \r\n",
                                          "k.txt");
    REQUIRE(t.size() == 2);
    CHECK_FALSE(t.has_stamps());
    CHECK(t.poses[0].translation() == Eigen::Vector3d(10, -0.25, 3));
    CHECK(t.poses[1].translation() == Eigen::Vector3d(0, 0, 0));
}

TEST_CASE("EuRoC CSV: spaces around fields, CRLF, extra columns") {
    const Trajectory t = parse_trajectory(
        "#timestamp [ns],p_x,p_y,p_z,q_w,q_x,q_y,q_z\r\n"
        "1403715524907143168, 1.0 ,2,3e0, 1,0,0,0 , 9, 8, 7, 6, 5, 4, 3, 2, 1, 0, -1, -2\r\n",
        "e.csv");
    REQUIRE(t.size() == 1);
    CHECK(t.stamps_ns == std::vector<std::int64_t>{1403715524907143168});
    CHECK(t.poses[0].translation() == Eigen::Vector3d(1, 2, 3));
    CHECK(t.poses[0].linear().isApprox(Eigen::Matrix3d::Identity()));
}

TEST_CASE("bad numbers and column counts name the line") {
    CHECK(error_of("1 0 0 0 0 0 0 1\r\n2 0 0 1e 0 0 0 1\r\n") == "t.txt:2: not a number: '1e'");
    CHECK(error_of("1 0 0 0.5x 0 0 0 1\n") == "t.txt:1: not a number: '0.5x'");
    CHECK(error_of("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1 7\n") == "t.txt:2: expected 8 tum columns, got 9");
    // far more fields than a line may hold: counted, not kept
    CHECK(error_of("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1 1\n") ==
          "t.txt:2: expected 8 tum columns, got 24");
    CHECK(error_of("1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0\n") == "t.txt:2: expected 8 tum columns, got 7");
}
