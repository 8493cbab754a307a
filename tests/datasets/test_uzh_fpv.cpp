// UZH-FPV text layout on small files written here (the shared data has only a ground-truth file of it),
// and the real ground-truth file through --groundtruth.
#include "datasets/readers/uzh_fpv.hpp"
#include "helpers.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>

using namespace slamfuse;

namespace {

/// A sequence of 3 stereo pairs of 8x6 images at 1.0, 1.1, 1.2 s, IMU rows every 50 ms from 0.95 s,
/// ground truth with ids, and a Kalibr camchain.
std::string write_sequence() {
    const std::string dir = test::temp_dir() + "/indoor_forward_0_snapdragon";
    std::filesystem::create_directories(dir + "/img");
    std::ofstream left(dir + "/left_images.txt"), right(dir + "/right_images.txt");
    left << "# id timestamp image_name\n";
    right << "# id timestamp image_name\n";
    for (int i = 0; i < 3; ++i) {
        cv::Mat img(6, 8, CV_8UC1, cv::Scalar(10 * i + 1));
        cv::imwrite(dir + "/img/image_0_" + std::to_string(i) + ".png", img);
        cv::imwrite(dir + "/img/image_1_" + std::to_string(i) + ".png", img + 100);
        left << i << " 1." << i << "00000 img/image_0_" << i << ".png\n";
        right << i << " 1." << i << "00000 img/image_1_" << i << ".png\n";
    }
    std::ofstream imu(dir + "/imu.txt");
    imu << "# id timestamp ang_vel_x ang_vel_y ang_vel_z lin_acc_x lin_acc_y lin_acc_z\n";
    for (int i = 0; i < 7; ++i)
        imu << i << " " << 0.95 + 0.05 * i << " 0.1 0.2 0.3 " << i << " 0 9.81\n";
    std::ofstream gt(dir + "/groundtruth.txt");
    gt << "# id timestamp tx ty tz qx qy qz qw\n";
    for (int i = 0; i < 4; ++i)
        gt << i << " 1.0" << i << " " << i << " 2 3 0 0 0 1\n";
    std::ofstream cal(dir + "/camchain-imucam-indoor_forward_calib_snapdragon.yaml");
    cal << "cam0:\n  T_cam_imu:\n  - [1.0, 0.0, 0.0, 0.1]\n  - [0.0, 1.0, 0.0, 0.2]\n  - [0.0, 0.0, 1.0, "
           "0.3]\n"
           "  - [0.0, 0.0, 0.0, 1.0]\n  cam_overlaps: [1]\n  camera_model: pinhole\n"
           "  distortion_coeffs: [-0.013, 0.021, -0.017, 0.005]\n  distortion_model: equidistant\n"
           "  intrinsics: [275.5, 275.1, 315.9, 233.7]\n  resolution: [8, 6]\n  rostopic: "
           "/snappy_cam/stereo_l\n"
           "cam1:\n  T_cam_imu:\n  - [1.0, 0.0, 0.0, -0.0]\n  - [0.0, 1.0, 0.0, 0.2]\n  - [0.0, 0.0, 1.0, "
           "0.3]\n"
           "  - [0.0, 0.0, 0.0, 1.0]\n  camera_model: pinhole\n  distortion_coeffs: [0, 0, 0, 0]\n"
           "  distortion_model: equidistant\n  intrinsics: [276.0, 276.1, 316.0, 234.0]\n  resolution: [8, "
           "6]\n";
    return dir;
}

datasets::UzhFpvOptions options(const std::string& dir, const std::string& gt = "") {
    datasets::UzhFpvOptions o;
    o.path = dir;
    o.groundtruth = gt;
    return o;
}

} // namespace

TEST_CASE("uzh-fpv: stereo pairs, Kalibr calibration, IMU batches, ground truth with ids") {
    const std::string dir = write_sequence();
    const auto c = test::convert([&](auto& ctx) { return datasets::convert_uzh_fpv(options(dir), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 3);
    const auto& cam0 = c.sensor("cam0");
    CHECK(cam0.intrinsics == std::array<double, 4>{275.5, 275.1, 315.9, 233.7});
    CHECK(cam0.distortion_model == "equidistant");
    CHECK(cam0.distortion == std::vector<double>{-0.013, 0.021, -0.017, 0.005});
    // T_body_cam = T_cam_imu^-1: with R = I, the translation is negated.
    CHECK(cam0.T_body_sensor.t == std::array<double, 3>{-0.1, -0.2, -0.3});
    CHECK(c.sensor("cam1").intrinsics[0] == 276.0);
    const auto left = c.of(stream::RecordType::Image, cam0.id);
    REQUIRE(left.size() == 3);
    CHECK(left[2]->meta.stamp_ns == 1'200'000'000);
    CHECK(test::image_of(*left[2]).data[0] == 21);
    CHECK(test::image_of(*c.of(stream::RecordType::Image, c.sensor("cam1").id)[2]).data[0] == 121);
    // IMU rows at 0.95 .. 1.25 s: frame 0 gets 0.95, 1.00; frame 1 1.05, 1.10; frame 2 1.15, 1.20; 1.25 is
    // left out.
    const auto imu = c.of(stream::RecordType::Imu, c.sensor("imu").id);
    REQUIRE(imu.size() == 3);
    for (const auto* r : imu)
        CHECK(test::imu_of(*r).size() == 2);
    CHECK(test::imu_of(*imu[1])[0].accel[0] == 2);
    REQUIRE(c.warnings.size() == 1);
    CHECK(c.warnings[0].find("1 IMU samples after the last frame") != std::string::npos);
    // Ground truth at 1.00 .. 1.03 s: all before frame 1 (1.1 s) except 1.00 (frame 0).
    const auto gt = c.of(stream::RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    REQUIRE(gt.size() == 4);
    CHECK(gt[0]->meta.frame_id == 0);
    CHECK(gt[1]->meta.frame_id == 1);
    CHECK(test::pose_of(*gt[3]).pose.t[0] == 3);
}

TEST_CASE("uzh-fpv: the real ground-truth file through --groundtruth") {
    const std::string dir = write_sequence();
    const std::string file =
        test::data_dir("uzh-fpv/indoor_forward_5_snapdragon/indoor_forward_5_snapdragon_with_gt.txt");
    const auto c =
        test::convert([&](auto& ctx) { return datasets::convert_uzh_fpv(options(dir, file), ctx); });
    const auto gt = c.of(stream::RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    const auto rows = test::text_rows(file);
    REQUIRE(rows.size() == 9650);
    REQUIRE(gt.size() == 9650);
    for (std::size_t k : {std::size_t{0}, std::size_t{9649}}) {
        CHECK(gt[k]->meta.stamp_ns == test::seconds_text_to_ns(rows[k][0]));
        CHECK(test::pose_of(*gt[k]).pose.t[0] == doctest::Approx(std::stod(rows[k][1])));
    }
}

TEST_CASE("uzh-fpv: left and right lists that disagree, a missing image") {
    std::string dir = write_sequence();
    test::sh("sed -i '$d' " + dir + "/right_images.txt");
    const auto a = test::sh(test::bin("slam-convert") + " uzh-fpv " + dir + " -o /dev/null --force");
    CHECK(a.exit_code == 1);
    CHECK(a.err.find("right_images.txt") != std::string::npos);
    dir = write_sequence();
    std::filesystem::remove(dir + "/img/image_0_1.png");
    const auto b = test::sh(test::bin("slam-convert") + " uzh-fpv " + dir + " -o /dev/null --force");
    CHECK(b.exit_code == 1);
    CHECK(b.err.find("image_0_1.png") != std::string::npos);
}
