// slam-convert export: trajectories back to files (compared with the dataset's own files), estimates with
// a final trajectory, PNGs of a frame range against the original images.
#include "support.hpp"

#include <doctest/doctest.h>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <unistd.h>

#include "helpers.hpp"
#include "stream/writer.hpp"

using namespace slamfuse;
namespace fs = std::filesystem;

namespace {
std::string convert_cmd() {
    return test::bin("slam-convert");
}
} // namespace

TEST_CASE("export: EuRoC ground truth as TUM equals the TUM file it came from") {
    const std::string dir = test::temp_dir();
    const std::string gt =
        test::data_dir("euroc/V1_01_easy/mav0/state_groundtruth_estimate0/groundtruth_tum.txt");
    REQUIRE(test::sh(convert_cmd() + " euroc " + test::data_dir("euroc/V1_01_easy") + " --groundtruth " + gt +
                     " -o " + dir + "/s.slf")
                .exit_code == 0);
    const auto r =
        test::sh(convert_cmd() + " export -i " + dir + "/s.slf --what gt --format tum -o " + dir + "/gt.txt");
    REQUIRE(r.exit_code == 0);
    const auto a = test::text_rows(gt), b = test::text_rows(dir + "/gt.txt");
    REQUIRE(a.size() == b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        CHECK(test::seconds_text_to_ns(a[i][0]) == test::seconds_text_to_ns(b[i][0]));
        for (int k = 1; k < 4; ++k)
            CHECK(std::stod(a[i][k]) == doctest::Approx(std::stod(b[i][k])).epsilon(1e-12));
        const double sign = std::stod(a[i][7]) * std::stod(b[i][7]) < 0 ? -1 : 1;
        for (int k = 4; k < 8; ++k)
            CHECK(std::stod(a[i][k]) == doctest::Approx(sign * std::stod(b[i][k])).epsilon(1e-5));
    }
}

TEST_CASE("export: KITTI odometry poses as KITTI equal poses/03.txt, images as PNG equal the originals") {
    const std::string dir = test::temp_dir();
    const std::string seq = test::data_dir("kitti/odometry/dataset/sequences/03");
    REQUIRE(test::sh(convert_cmd() + " kitti " + seq + " -o " + dir + "/s.slf").exit_code == 0);
    const auto r = test::sh(convert_cmd() + " export -i " + dir + "/s.slf --format kitti -o " + dir +
                            "/03.txt --times " + dir + "/times.txt --images " + dir +
                            "/png --frames 1:2 --image-sensor image_0");
    REQUIRE(r.exit_code == 0);
    const auto a = test::text_rows(test::data_dir("kitti/odometry/dataset/poses/03.txt")),
               b = test::text_rows(dir + "/03.txt");
    REQUIRE(a.size() == 5);
    REQUIRE(b.size() == 5);
    for (std::size_t i = 0; i < 5; ++i)
        for (int k = 0; k < 12; ++k)
            CHECK(std::stod(a[i][k]) == doctest::Approx(std::stod(b[i][k])).scale(1).epsilon(1e-5));
    CHECK(test::text_rows(dir + "/times.txt").size() == 5);
    CHECK(fs::exists(dir + "/png/image_0/000001.png"));
    CHECK(fs::exists(dir + "/png/image_0/000002.png"));
    CHECK_FALSE(fs::exists(dir + "/png/image_0/000000.png"));
    CHECK_FALSE(fs::exists(dir + "/png/image_1"));
    const cv::Mat original = cv::imread(seq + "/image_0/000002.png", cv::IMREAD_UNCHANGED);
    const cv::Mat exported = cv::imread(dir + "/png/image_0/000002.png", cv::IMREAD_UNCHANGED);
    REQUIRE(!original.empty());
    REQUIRE(exported.size() == original.size());
    CHECK(cv::countNonZero(original != exported) == 0);
}

TEST_CASE("export: estimates, the final trajectory first, several sensors need --sensor") {
    const std::string dir = test::temp_dir();
    const std::string path = dir + "/est.slf";
    {
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        stream::Writer w(fd);
        w.write(stream::StreamInfo{"test", "est", "", {}});
        for (std::uint16_t id : {0, 1}) {
            stream::SensorInfo s;
            s.id = id;
            s.kind = stream::SensorKind::Estimate;
            s.name = id == 0 ? "orb" : "loam";
            w.write(s);
        }
        for (std::uint64_t f = 0; f < 3; ++f) {
            stream::Pose p;
            p.t = {double(f), 0, 0};
            w.write(stream::RecordType::EstimatedPose, {0, f, std::int64_t(f) * 1'000'000'000},
                    stream::encode(stream::PoseRecord{p, 0}));
            p.t = {double(f), 1, 0};
            w.write(stream::RecordType::EstimatedPose, {1, f, std::int64_t(f) * 1'000'000'000},
                    stream::encode(stream::PoseRecord{p, 0}));
        }
        stream::Pose fin;
        fin.t = {9, 9, 9};
        w.write(stream::RecordType::EstimatedPose, {0, 2, 2'000'000'000},
                stream::encode(stream::PoseRecord{fin, stream::kPoseFinal}));
        w.finish();
        ::close(fd);
    }
    const auto several = test::sh(convert_cmd() + " export -i " + path + " --what est");
    CHECK(several.exit_code == 1);
    CHECK(several.err.find("--sensor") != std::string::npos);
    const auto loam = test::sh(convert_cmd() + " export -i " + path + " --what est --sensor loam");
    REQUIRE(loam.exit_code == 0);
    std::istringstream ls(loam.out);
    std::vector<std::string> lines;
    for (std::string l; std::getline(ls, l);)
        if (!l.empty() && l[0] != '#') lines.push_back(l);
    REQUIRE(lines.size() == 3);
    CHECK(lines[1].rfind("1.000000000 1 1 0 ", 0) == 0);
    const auto orb = test::sh(convert_cmd() + " export -i " + path + " --what est --sensor orb");
    REQUIRE(orb.exit_code == 0);
    CHECK(orb.out.find("2.000000000 9 9 9") != std::string::npos); // only the final trajectory
    CHECK(test::sh(convert_cmd() + " export -i " + path + " --what gt").exit_code == 1);
    CHECK(
        test::sh(convert_cmd() + " export -i " + path + " --what est --sensor orb --format xyz").exit_code ==
        2);
}

TEST_CASE("export: a truncated stream exits 3 and writes no trajectory file") {
    const std::string dir = test::temp_dir();
    REQUIRE(test::sh(convert_cmd() + " synthetic --sensors imu --frames 20 -o " + dir + "/s.slf").exit_code ==
            0);
    REQUIRE(test::sh("head -c 3000 " + dir + "/s.slf > " + dir + "/cut.slf").exit_code == 0);
    const auto r = test::sh(convert_cmd() + " export -i " + dir + "/cut.slf -o " + dir + "/gt.txt");
    CHECK(r.exit_code == 3);
    CHECK_FALSE(fs::exists(dir + "/gt.txt"));
}
