// Input metrics on real TUM images against plain loops written here (OpenCV only decodes the PNGs).
#include "eval/input_metrics.hpp"
#include "support.hpp"

#include <algorithm>
#include <cmath>
#include <doctest/doctest.h>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

using namespace slamfuse;

namespace {

std::string first_png(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(dir))
        names.push_back(e.path().string());
    std::sort(names.begin(), names.end());
    REQUIRE(!names.empty());
    return names.front();
}

stream::Image view(const cv::Mat& m, stream::PixelFormat f) {
    return {static_cast<std::uint32_t>(m.cols),
            static_cast<std::uint32_t>(m.rows),
            static_cast<std::uint32_t>(m.step[0]),
            f,
            0,
            m.data};
}

/// Tenengrad by hand: 3x3 Sobel with the border reflected without repeating the edge (reflect 101).
double tenengrad(const cv::Mat& g) {
    const auto px = [&](int y, int x) {
        y = y < 0 ? -y : (y >= g.rows ? 2 * g.rows - 2 - y : y);
        x = x < 0 ? -x : (x >= g.cols ? 2 * g.cols - 2 - x : x);
        return double(g.at<std::uint8_t>(y, x));
    };
    double sum = 0;
    for (int y = 0; y < g.rows; ++y)
        for (int x = 0; x < g.cols; ++x) {
            const double gx = (px(y - 1, x + 1) + 2 * px(y, x + 1) + px(y + 1, x + 1)) -
                              (px(y - 1, x - 1) + 2 * px(y, x - 1) + px(y + 1, x - 1));
            const double gy = (px(y + 1, x - 1) + 2 * px(y + 1, x) + px(y + 1, x + 1)) -
                              (px(y - 1, x - 1) + 2 * px(y - 1, x) + px(y - 1, x + 1));
            sum += std::sqrt(gx * gx + gy * gy);
        }
    return sum / (double(g.cols) * g.rows);
}

} // namespace

TEST_CASE("image metrics of a real TUM frame equal plain loops") {
    const cv::Mat gray =
        cv::imread(first_png(test::data_dir("tum/rgbd_dataset_freiburg3_teddy/rgb")), cv::IMREAD_GRAYSCALE);
    REQUIRE(gray.cols == 640);
    double sum = 0, sq = 0;
    for (int y = 0; y < gray.rows; ++y)
        for (int x = 0; x < gray.cols; ++x)
            sum += gray.at<std::uint8_t>(y, x);
    const double n = double(gray.cols) * gray.rows, mean = sum / n;
    for (int y = 0; y < gray.rows; ++y)
        for (int x = 0; x < gray.cols; ++x)
            sq += (gray.at<std::uint8_t>(y, x) - mean) * (gray.at<std::uint8_t>(y, x) - mean);
    const eval::ImageMetrics m = eval::image_metrics(view(gray, stream::PixelFormat::Mono8));
    CHECK(m.brightness == doctest::Approx(mean).epsilon(1e-12));
    CHECK(m.contrast == doctest::Approx(std::sqrt(sq / n)).epsilon(1e-9));
    CHECK(m.sharpness == doctest::Approx(tenengrad(gray)).epsilon(1e-9));
    CHECK(m.keypoints > 100);
    CHECK(m.keypoints <= 1000);
    CHECK(eval::image_metrics(view(gray, stream::PixelFormat::Mono8), 200).keypoints <= 200);

    cv::Mat blurred;
    cv::blur(gray, blurred, {9, 9});
    const eval::ImageMetrics b = eval::image_metrics(view(blurred, stream::PixelFormat::Mono8));
    CHECK(b.sharpness < 0.75 * m.sharpness);
    CHECK(b.keypoints < m.keypoints);
    CHECK(b.brightness == doctest::Approx(m.brightness).epsilon(0.01));
}

TEST_CASE("depth valid ratio of a real TUM depth image") {
    const cv::Mat depth =
        cv::imread(first_png(test::data_dir("tum/rgbd_dataset_freiburg3_teddy/depth")), cv::IMREAD_UNCHANGED);
    REQUIRE(depth.type() == CV_16UC1);
    std::size_t valid = 0;
    for (int y = 0; y < depth.rows; ++y)
        for (int x = 0; x < depth.cols; ++x)
            valid += depth.at<std::uint16_t>(y, x) != 0;
    const double ratio = eval::depth_valid_ratio(view(depth, stream::PixelFormat::Depth16));
    CHECK(ratio == doctest::Approx(double(valid) / (depth.cols * depth.rows)));
    CHECK(ratio > 0.3);
    CHECK(ratio < 1.0);
    CHECK_THROWS_AS(eval::image_metrics(view(depth, stream::PixelFormat::Depth16)), std::invalid_argument);
}
