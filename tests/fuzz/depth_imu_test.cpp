// Depth perturbations on a real TUM depth image, IMU perturbations on real EuRoC samples.
#include "fuzz/depth.hpp"
#include "fuzz/imu.hpp"
#include "support.hpp"

#include <cmath>
#include <doctest/doctest.h>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

using namespace slamfuse;

namespace {

cv::Mat tum_depth_metres() {
    const std::string path = test::data_dir("tum/rgbd_dataset_freiburg3_teddy/depth/1341841873.405990.png");
    const cv::Mat raw = cv::imread(path, cv::IMREAD_UNCHANGED);
    REQUIRE_MESSAGE(raw.type() == CV_16U, "cannot read " << path << " (set SLAM_DATA)");
    cv::Mat m;
    raw.convertTo(m, CV_32F, 1.0 / 5000); // TUM: metres = value / 5000
    return m;
}
cv::Mat apply(const std::string& kind, const fuzz::Values& v, const cv::Mat& in, std::uint64_t seed = 1) {
    cv::Mat m = in.clone();
    fuzz::perturb_depth(kind, v, m, seed);
    return m;
}

std::vector<stream::ImuSample> euroc_imu() {
    const std::string path = test::data_dir("euroc/V1_01_easy/mav0/imu0/data.csv");
    std::ifstream in(path);
    REQUIRE_MESSAGE(in, "cannot read " << path);
    std::vector<stream::ImuSample> out;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        std::replace(line.begin(), line.end(), ',', ' ');
        std::istringstream row(line);
        stream::ImuSample s{};
        row >> s.stamp_ns >> s.gyro[0] >> s.gyro[1] >> s.gyro[2] >> s.accel[0] >> s.accel[1] >> s.accel[2];
        out.push_back(s);
    }
    REQUIRE(out.size() > 400);
    return out;
}

} // namespace

TEST_CASE("fuzz depth: range limits and quantisation, checked pixel by pixel") {
    const cv::Mat in = tum_depth_metres();
    const cv::Mat limited = apply("depth_range", {{"min_m", 1.0}, {"max_m", 2.0}}, in);
    const cv::Mat quant = apply("depth_quantise", {{"step_m", 0.05}}, in);
    std::size_t wrong = 0, valid = 0;
    for (int y = 0; y < in.rows; ++y)
        for (int x = 0; x < in.cols; ++x) {
            const float z = in.at<float>(y, x);
            const float want = (z >= 1.0f && z <= 2.0f) ? z : 0.0f;
            wrong += limited.at<float>(y, x) != want;
            if (z > 0) {
                ++valid;
                const double q = quant.at<float>(y, x);
                wrong += std::abs(q - z) > 0.025 + 1e-6;
                wrong += std::abs(q / 0.05 - std::round(q / 0.05)) > 1e-3;
            } else {
                wrong += quant.at<float>(y, x) != 0;
            }
        }
    CHECK(valid > 100000);
    CHECK(wrong == 0);
}

TEST_CASE("fuzz depth: range-dependent noise has sigma0 + sigma2 z^2, random holes take their fraction") {
    const cv::Mat in = tum_depth_metres();
    const double s0 = 0.002, s2 = 0.004;
    const cv::Mat noisy = apply("depth_noise", {{"sigma0", s0}, {"sigma2", s2}}, in, 5);
    double sum2 = 0;
    std::size_t n = 0, holes_in = 0, holes_out = 0;
    for (int y = 0; y < in.rows; ++y)
        for (int x = 0; x < in.cols; ++x) {
            const double z = in.at<float>(y, x);
            if (z <= 0) continue;
            const double e = (noisy.at<float>(y, x) - z) / (s0 + s2 * z * z);
            sum2 += e * e;
            ++n;
        }
    CHECK(std::sqrt(sum2 / n) == doctest::Approx(1.0).epsilon(0.02));
    const cv::Mat holes = apply("depth_holes", {{"fraction", 0.2}}, in, 6);
    for (int y = 0; y < in.rows; ++y)
        for (int x = 0; x < in.cols; ++x) {
            if (in.at<float>(y, x) <= 0) continue;
            ++holes_in;
            holes_out += holes.at<float>(y, x) == 0;
            if (holes.at<float>(y, x) != 0) REQUIRE(holes.at<float>(y, x) == in.at<float>(y, x));
        }
    CHECK(double(holes_out) / holes_in == doctest::Approx(0.2).epsilon(0.03));
}

TEST_CASE("fuzz depth: edge holes remove exactly the pixels beside a depth jump") {
    cv::Mat step(10, 10, CV_32F, cv::Scalar(1.0f));
    step.colRange(5, 10).setTo(3.0f); // a 2 m jump between columns 4 and 5
    const cv::Mat one = apply("depth_edge_holes", {{"jump_m", 0.5}, {"width", 1}}, step);
    for (int y = 0; y < 10; ++y)
        for (int x = 0; x < 10; ++x)
            CHECK((one.at<float>(y, x) == 0) == (x == 4 || x == 5));
    const cv::Mat two = apply("depth_edge_holes", {{"jump_m", 0.5}, {"width", 2}}, step);
    for (int x = 0; x < 10; ++x)
        CHECK((two.at<float>(5, x) == 0) == (x >= 3 && x <= 6));
    CHECK(cv::countNonZero(apply("depth_edge_holes", {{"jump_m", 2.5}, {"width", 1}}, step) == 0) == 0);
    // On the real image, every removed pixel had a valid 4-neighbour more than 0.1 m away.
    const cv::Mat in = tum_depth_metres();
    const cv::Mat real = apply("depth_edge_holes", {{"jump_m", 0.1}, {"width", 1}}, in);
    std::size_t removed = 0, unexplained = 0;
    for (int y = 1; y + 1 < in.rows; ++y)
        for (int x = 1; x + 1 < in.cols; ++x) {
            const float z = in.at<float>(y, x);
            if (z <= 0 || real.at<float>(y, x) != 0) continue;
            ++removed;
            bool jump = false;
            for (auto [dx, dy] : {std::pair{1, 0}, std::pair{-1, 0}, std::pair{0, 1}, std::pair{0, -1}}) {
                const float n = in.at<float>(y + dy, x + dx);
                jump |= n > 0 && std::abs(n - z) > 0.1f;
            }
            unexplained += !jump;
        }
    CHECK(removed > 100);
    CHECK(unexplained == 0);
}

TEST_CASE("fuzz imu: bias, scale, noise, spikes and dropout on real EuRoC samples") {
    const auto in = euroc_imu();
    auto apply_imu = [&](const std::string& kind, const fuzz::Values& v, std::uint64_t seed = 1) {
        auto s = in;
        fuzz::perturb_imu(kind, v, s, seed);
        return s;
    };
    const auto biased = apply_imu("imu_bias", {{"gyro_x", 0.01},
                                               {"gyro_y", 0},
                                               {"gyro_z", -0.02},
                                               {"accel_x", 0},
                                               {"accel_y", 0.5},
                                               {"accel_z", 0}});
    const auto scaled = apply_imu("imu_scale", {{"gyro", 1.1}, {"accel", 0.9}});
    for (std::size_t i = 0; i < in.size(); ++i) {
        CHECK(biased[i].gyro[0] == doctest::Approx(in[i].gyro[0] + 0.01));
        CHECK(biased[i].gyro[2] == doctest::Approx(in[i].gyro[2] - 0.02));
        CHECK(biased[i].accel[1] == doctest::Approx(in[i].accel[1] + 0.5));
        CHECK(biased[i].stamp_ns == in[i].stamp_ns);
        CHECK(scaled[i].gyro[1] == doctest::Approx(in[i].gyro[1] * 1.1));
        CHECK(scaled[i].accel[2] == doctest::Approx(in[i].accel[2] * 0.9));
    }
    const auto noisy = apply_imu("imu_noise", {{"gyro_stddev", 0.01}, {"accel_stddev", 0.1}}, 3);
    double g2 = 0, a2 = 0;
    for (std::size_t i = 0; i < in.size(); ++i)
        for (int k = 0; k < 3; ++k) {
            g2 += std::pow(noisy[i].gyro[k] - in[i].gyro[k], 2);
            a2 += std::pow(noisy[i].accel[k] - in[i].accel[k], 2);
        }
    CHECK(std::sqrt(g2 / (3.0 * in.size())) == doctest::Approx(0.01).epsilon(0.1));
    CHECK(std::sqrt(a2 / (3.0 * in.size())) == doctest::Approx(0.1).epsilon(0.1));

    const auto spiked = apply_imu("imu_spikes", {{"probability", 0.1}, {"gyro", 5}, {"accel", 40}}, 4);
    std::size_t spikes = 0;
    for (std::size_t i = 0; i < in.size(); ++i) {
        int changed = 0;
        for (int k = 0; k < 3; ++k)
            if (spiked[i].gyro[k] != in[i].gyro[k]) {
                ++changed;
                CHECK(std::abs(spiked[i].gyro[k] - in[i].gyro[k]) == doctest::Approx(5));
            }
        CHECK(changed <= 1);
        spikes += changed;
    }
    CHECK(spikes > 25); // about 49 of 491
    CHECK(spikes < 80);
    const auto thinned = apply_imu("imu_dropout", {{"probability", 0.5}}, 5);
    CHECK(thinned.size() > in.size() * 0.4);
    CHECK(thinned.size() < in.size() * 0.6);
    for (std::size_t i = 1; i < thinned.size(); ++i)
        CHECK(thinned[i].stamp_ns > thinned[i - 1].stamp_ns);
}
