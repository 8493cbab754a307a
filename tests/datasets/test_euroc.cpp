// EuRoC V1_01_easy: stereo counts, sensor.yaml calibration, IMU batching, ground truth from a TUM file
// and from the official data.csv (V1_02_medium's).
#include "datasets/readers/euroc.hpp"
#include "helpers.hpp"
#include "support.hpp"

#include <doctest/doctest.h>
#include <filesystem>

using namespace slamfuse;
namespace fs = std::filesystem;

namespace {
const std::string kV101 = "/euroc/V1_01_easy";
}

TEST_CASE("euroc: 30 stereo pairs, calibration, IMU rows in the frames they precede, TUM ground truth") {
    const std::string dir = test::data_dir(kV101);
    const std::string gt_file = dir + "/mav0/state_groundtruth_estimate0/groundtruth_tum.txt";
    const auto c = test::convert(
        [&](auto& ctx) { return datasets::convert_euroc(test::euroc_options(dir, gt_file), ctx); });
    REQUIRE(c.complete);
    CHECK(c.frames == 30);
    CHECK(c.info.sequence == "V1_01_easy");
    const auto& cam0 = c.sensor("cam0");
    const auto& cam1 = c.sensor("cam1");
    CHECK(cam0.width == 752);
    CHECK(cam0.height == 480);
    CHECK(cam0.rate_hz == 20);
    CHECK(cam0.intrinsics == std::array<double, 4>{458.654, 457.296, 367.215, 248.375});
    CHECK(cam0.distortion_model == "radtan");
    CHECK(cam0.distortion == std::vector<double>{-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05});
    CHECK(cam0.T_body_sensor.t == std::array<double, 3>{-0.0216401454975, -0.064676986768, 0.00981073058949});
    CHECK(cam1.intrinsics[0] == 457.587);
    const auto& imu = c.sensor("imu0");
    CHECK(imu.rate_hz == 200);
    CHECK(imu.gyro_noise == 1.6968e-04);
    CHECK(imu.accel_random_walk == 3.0e-3);

    const auto left = c.of(stream::RecordType::Image, cam0.id);
    const auto right = c.of(stream::RecordType::Image, cam1.id);
    REQUIRE(left.size() == 30);
    REQUIRE(right.size() == 30);
    const auto csv = test::text_rows(dir + "/mav0/cam0/data.csv");
    CHECK(left.front()->meta.stamp_ns == std::stoll(csv.front()[0]));
    CHECK(left.back()->meta.stamp_ns == std::stoll(csv.back()[0]));
    CHECK(left.front()->meta.stamp_ns == 1403715274312143104);

    // IMU: every row up to the last frame, each batch within (previous frame, this frame].
    const auto imu_rows = test::text_rows(dir + "/mav0/imu0/data.csv");
    REQUIRE(imu_rows.size() == 491);
    std::size_t upto_last = 0;
    for (const auto& r : imu_rows)
        upto_last += std::stoll(r[0]) <= left.back()->meta.stamp_ns;
    std::size_t total = 0;
    for (const auto* r : c.of(stream::RecordType::Imu, imu.id)) {
        const auto samples = test::imu_of(*r);
        const auto f = r->meta.frame_id;
        for (const auto& s : samples) {
            REQUIRE(s.stamp_ns <= left[f]->meta.stamp_ns);
            if (f > 0) REQUIRE(s.stamp_ns > left[f - 1]->meta.stamp_ns);
        }
        total += samples.size();
    }
    CHECK(total == upto_last);
    const auto first = test::imu_of(*c.of(stream::RecordType::Imu, imu.id).front()).front();
    CHECK(first.stamp_ns == std::stoll(imu_rows[0][0]));
    CHECK(first.gyro[0] == std::stod(imu_rows[0][1]));
    CHECK(first.accel[2] == std::stod(imu_rows[0][6]));

    const auto gt = c.of(stream::RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    const auto gt_rows = test::text_rows(gt_file);
    REQUIRE(gt.size() == gt_rows.size());
    CHECK(gt.size() == 313);
    for (std::size_t k : {std::size_t{0}, gt.size() - 1}) {
        const auto p = test::pose_of(*gt[k]).pose;
        CHECK(gt[k]->meta.stamp_ns == test::seconds_text_to_ns(gt_rows[k][0]));
        for (int i = 0; i < 3; ++i)
            CHECK(p.t[i] == doctest::Approx(std::stod(gt_rows[k][1 + i])));
    }
}

TEST_CASE("euroc: ground truth from the official data.csv (17 columns, w first)") {
    // A folder with V1_01's sensors and V1_02's ground-truth CSV (its poses all come after the frames).
    const std::string dir = test::temp_dir() + "/seq";
    const std::string src = test::data_dir(kV101) + "/mav0";
    fs::create_directories(dir + "/mav0/state_groundtruth_estimate0");
    for (const char* s : {"cam0", "cam1", "imu0"})
        fs::create_directory_symlink(fs::absolute(src + "/" + s), dir + "/mav0/" + s);
    const std::string csv = test::data_dir("euroc/V1_02_medium/mav0/state_groundtruth_estimate0/data.csv");
    fs::create_symlink(fs::absolute(csv), dir + "/mav0/state_groundtruth_estimate0/data.csv");
    const auto c =
        test::convert([&](auto& ctx) { return datasets::convert_euroc(test::euroc_options(dir, ""), ctx); });
    const auto gt = c.of(stream::RecordType::GroundTruthPose, c.sensor("groundtruth").id);
    REQUIRE(gt.size() == 16702);
    const auto rows = test::text_rows(csv);
    const auto p = test::pose_of(*gt.front()).pose;
    CHECK(gt.front()->meta.stamp_ns == std::stoll(rows[0][0]));
    CHECK(p.t[0] == doctest::Approx(std::stod(rows[0][1])));
    const double sign = p.q[3] * std::stod(rows[0][4]) < 0 ? -1 : 1;
    CHECK(sign * p.q[3] == doctest::Approx(std::stod(rows[0][4]))); // w
    CHECK(sign * p.q[0] == doctest::Approx(std::stod(rows[0][5]))); // x
    CHECK(gt.back()->meta.frame_id == 29);                          // after the last frame: they go with it
}
